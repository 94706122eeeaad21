// set_default_threads (hillshadow/shadow.hpp): the team size of every parallel step that is
// given no count of its own, and what threads = 0 means.
#include <gtest/gtest.h>

#include <omp.h>

#include "hillshadow/shadow.hpp"

namespace hillshadow::test {
namespace {

/// The team a default parallel region gets.
int default_team() {
    int team = 0;
#pragma omp parallel
    {
#pragma omp single
        team = omp_get_num_threads();
    }
    return team;
}

TEST(DefaultThreads, SetsTheTeamOfRegionsWithoutACountAndZeroRestoresIt) {
    const int initial = omp_get_max_threads();
    set_default_threads(1);
    EXPECT_EQ(default_team(), 1);
    set_default_threads(0);
    EXPECT_EQ(omp_get_max_threads(), initial);
    // At most 4 per core, as every thread count of the library.
    set_default_threads(1 << 20);
    EXPECT_EQ(omp_get_max_threads(), 4 * omp_get_num_procs());
    set_default_threads(0);
    EXPECT_EQ(omp_get_max_threads(), initial);
}

}  // namespace
}  // namespace hillshadow::test
