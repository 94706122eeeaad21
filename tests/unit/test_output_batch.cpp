// OutputBatch: outputs committed together. Every path appears on commit(); on a failed write,
// a failed commit or destruction without commit none of the new files appears, earlier files of
// the same names keep their content, and no temporary (or backup) is left in the directory.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"
#include "hillshadow/raster.hpp"
#include "unit/test_io_support.hpp"

namespace hillshadow {
namespace {

namespace fs = std::filesystem;

// Float32, so that read_dem reads it back (EXR and GeoTIFF); PNG holds UInt8 only.
OutputRaster small_mask(std::uint8_t value) {
    return OutputRaster::floats(8, 6, std::vector<float>(48, float(value)));
}
OutputRaster small_bytes(std::uint8_t value) {
    return OutputRaster::bytes(8, 6, {std::vector<std::uint8_t>(48, value)}, 255);
}

std::string content_of(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(OutputBatch, CommitPutsEveryOutputInPlace) {
    const std::string dir = test::scratch_dir_for_this_test();
    write_text(dir + "/a.tif", "old a");
    OutputBatch batch;
    batch.write_raster(dir + "/a.tif", small_mask(1), Georef{}, WriteOptions{});
    batch.write_raster(dir + "/b.png", small_bytes(0), Georef{}, WriteOptions{});
    batch.write_raster(dir + "/c.exr", small_mask(1), Georef{}, WriteOptions{});
    EXPECT_EQ(batch.paths(), (std::vector<std::string>{dir + "/a.tif", dir + "/b.png", dir + "/c.exr"}));
    // Written and verified, but not yet in place: the earlier a.tif is untouched.
    EXPECT_EQ(content_of(dir + "/a.tif"), "old a");
    EXPECT_FALSE(fs::exists(dir + "/b.png"));
    batch.commit();
    EXPECT_EQ(test::files_in(dir), (std::vector<std::string>{"a.tif", "b.png", "c.exr"}));
    EXPECT_EQ(read_dem(dir + "/a.tif").heights, std::vector<float>(48, 1.0f));
    EXPECT_EQ(read_dem(dir + "/c.exr").heights, std::vector<float>(48, 1.0f));
    EXPECT_THROW(batch.commit(), Error);
    EXPECT_THROW(batch.write_raster(dir + "/d.tif", small_mask(1), Georef{}, WriteOptions{}), Error);
}

TEST(OutputBatch, DestroyedWithoutCommitLeavesEverythingAsItWas) {
    const std::string dir = test::scratch_dir_for_this_test();
    write_text(dir + "/a.tif", "old a");
    {
        OutputBatch batch;
        batch.write_raster(dir + "/a.tif", small_mask(1), Georef{}, WriteOptions{});
        batch.write_raster(dir + "/b.tif", small_mask(1), Georef{}, WriteOptions{});
        EXPECT_EQ(test::files_in(dir).size(), 3u);  // a.tif and the two temporaries
    }
    EXPECT_EQ(test::files_in(dir), std::vector<std::string>{"a.tif"});
    EXPECT_EQ(content_of(dir + "/a.tif"), "old a");
}

TEST(OutputBatch, AFailedWriteLeavesTheBatchUsableAndNothingInPlace) {
    const std::string dir = test::scratch_dir_for_this_test();
    fs::create_directory(dir + "/taken.tif");
    OutputBatch batch;
    batch.write_raster(dir + "/a.tif", small_mask(1), Georef{}, WriteOptions{});
    EXPECT_THROW(batch.write_raster(dir + "/taken.tif", small_mask(1), Georef{}, WriteOptions{}), Error);
    EXPECT_THROW(batch.write_raster(dir + "/a.tif", small_mask(0), Georef{}, WriteOptions{}), Error);  // twice
    EXPECT_THROW(batch.write_raster(dir + "/./a.tif", small_mask(0), Georef{}, WriteOptions{}), Error);
    EXPECT_THROW(batch.write_raster(dir + "/x.foo", small_mask(0), Georef{}, WriteOptions{}), UsageError);
    EXPECT_EQ(batch.paths(), std::vector<std::string>{dir + "/a.tif"});
    EXPECT_FALSE(fs::exists(dir + "/a.tif"));
    batch.write_raster(dir + "/b.tif", small_mask(1), Georef{}, WriteOptions{});
    batch.commit();
    EXPECT_EQ(test::files_in(dir), (std::vector<std::string>{"a.tif", "b.tif", "taken.tif"}));
}

TEST(OutputBatch, AFailedCommitPutsTheEarlierFilesBack) {
    const std::string dir = test::scratch_dir_for_this_test();
    write_text(dir + "/a.tif", "old a");
    write_text(dir + "/c.tif", "old c");
    OutputBatch batch;
    batch.write_raster(dir + "/a.tif", small_mask(1), Georef{}, WriteOptions{});  // replaces a file
    batch.write_raster(dir + "/b.tif", small_mask(1), Georef{}, WriteOptions{});  // a new name
    batch.write_raster(dir + "/c.tif", small_mask(1), Georef{}, WriteOptions{});
    batch.write_raster(dir + "/d.tif", small_mask(1), Georef{}, WriteOptions{});
    // d.tif's temporary disappears after its write: its rename fails during the commit, after
    // a.tif, b.tif and c.tif were renamed.
    int removed = 0;
    for (const std::string& name : test::files_in(dir))
        if (name.rfind(".d.tmp.", 0) == 0) removed += fs::remove(dir + "/" + name);
    ASSERT_EQ(removed, 1);
    try {
        batch.commit();
        FAIL() << "commit succeeded";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), dir + "/d.tif: cannot write: rename: No such file or directory");
    }
    EXPECT_EQ(test::files_in(dir), (std::vector<std::string>{"a.tif", "c.tif"}));
    EXPECT_EQ(content_of(dir + "/a.tif"), "old a");
    EXPECT_EQ(content_of(dir + "/c.tif"), "old c");
    EXPECT_THROW(batch.commit(), Error);  // a batch commits once
}

TEST(OutputBatch, ADirectoryInTheWayFailsTheCommitBeforeAnyRename) {
    const std::string dir = test::scratch_dir_for_this_test();
    {
        OutputBatch batch;
        batch.write_raster(dir + "/a.tif", small_mask(1), Georef{}, WriteOptions{});
        batch.write_raster(dir + "/b.tif", small_mask(1), Georef{}, WriteOptions{});
        fs::create_directory(dir + "/b.tif");
        EXPECT_THROW(batch.commit(), Error);
    }
    EXPECT_EQ(test::files_in(dir), std::vector<std::string>{"b.tif"});
}

TEST(OutputBatch, ASignalRemovesTheTemporariesOfAnUncommittedBatch) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const std::string dir = test::scratch_dir_for_this_test();
    write_text(dir + "/a.tif", "old a");
    EXPECT_EXIT(
        {
            install_interrupt_cleanup();
            OutputBatch batch;
            batch.write_raster(dir + "/a.tif", small_mask(1), Georef{}, WriteOptions{});
            batch.write_raster(dir + "/b.png", small_bytes(1), Georef{}, WriteOptions{});
            if (test::files_in(dir).size() != 3) std::exit(3);
            std::raise(SIGTERM);
        },
        ::testing::KilledBySignal(SIGTERM), "");
    EXPECT_EQ(test::files_in(dir), std::vector<std::string>{"a.tif"});
    EXPECT_EQ(content_of(dir + "/a.tif"), "old a");
}

}  // namespace
}  // namespace hillshadow
