// Atomic outputs: the temporary file's name and lifetime, and the interrupt handlers that
// remove pending temporaries before the process dies of the signal.
#include <csignal>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"
#include "io/atomic_file.hpp"
#include "unit/test_io_support.hpp"

namespace hillshadow {
namespace {

namespace fs = std::filesystem;

bool looks_like_temp_of(const std::string& temp, const std::string& dir, const std::string& stem,
                        const std::string& ext) {
    const fs::path p(temp);
    const std::string name = p.filename().string();
    const std::string prefix = "." + stem + ".tmp.";
    return p.parent_path() == fs::path(dir) && name.rfind(prefix, 0) == 0 &&
           name.size() == prefix.size() + 6 + ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0;
}

TEST(PendingOutput, TemporaryIsHiddenBesideTheTargetAndKeepsTheExtension) {
    const std::string dir = test::scratch_dir("pending_name");
    io::PendingOutput pending(dir + "/shade.tif");
    EXPECT_TRUE(looks_like_temp_of(pending.temp_path(), dir, "shade", ".tif")) << pending.temp_path();
    EXPECT_TRUE(fs::exists(pending.temp_path()));
    io::PendingOutput other(dir + "/shade.tif");
    EXPECT_NE(other.temp_path(), pending.temp_path());
}

TEST(PendingOutput, RemovedUnlessCommitted) {
    const std::string dir = test::scratch_dir("pending_life");
    std::string temp;
    {
        io::PendingOutput pending(dir + "/a.png");
        temp = pending.temp_path();
        std::ofstream(temp) << "partial";
    }
    EXPECT_FALSE(fs::exists(temp));
    EXPECT_TRUE(test::files_in(dir).empty());
    {
        io::PendingOutput pending(dir + "/a.png");
        std::ofstream(pending.temp_path()) << "complete";
        pending.commit();
    }
    EXPECT_EQ(test::files_in(dir), std::vector<std::string>{"a.png"});
    std::ifstream in(dir + "/a.png");
    std::string text;
    in >> text;
    EXPECT_EQ(text, "complete");
}

TEST(PendingOutput, PermissionsFollowTheUmask) {
    const std::string dir = test::scratch_dir("pending_mode");
    const mode_t saved = ::umask(022);
    {
        io::PendingOutput pending(dir + "/m.tif");
        pending.commit();
    }
    ::umask(saved);
    struct stat st {};
    ASSERT_EQ(::stat((dir + "/m.tif").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(PendingOutput, MissingDirectoryIsAnError) {
    const std::string target = test::scratch_dir("pending_missing") + "/no/such/x.tif";
    try {
        io::PendingOutput pending(target);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(target + ": cannot write: ", 0), 0u) << e.what();
    }
}

// The child process (a re-run of this test, hence "threadsafe") creates a pending output, notes
// its temporary's name, and raises the signal; it must die of that signal with the file gone.
TEST(InterruptCleanup, SignalsRemovePendingTemporariesAndStillKill) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        SCOPED_TRACE(sig);
        const std::string dir = test::scratch_dir("interrupt_" + std::to_string(sig));
        const std::string marker = dir + "/marker";
        EXPECT_EXIT(
            {
                install_interrupt_cleanup();
                io::PendingOutput pending(dir + "/result.tif");
                std::ofstream(marker) << pending.temp_path();
                std::raise(sig);
            },
            ::testing::KilledBySignal(sig), "");
        std::string temp;
        std::ifstream(marker) >> temp;
        EXPECT_TRUE(looks_like_temp_of(temp, dir, "result", ".tif")) << temp;
        EXPECT_FALSE(fs::exists(temp));
        EXPECT_EQ(test::files_in(dir), std::vector<std::string>{"marker"});
    }
}

}  // namespace
}  // namespace hillshadow
