// Every catchable signal whose default action ends the process removes the pending temporary
// files before the process dies of it (SIGQUIT, SIGXFSZ, SIGPIPE, SIGALRM, SIGUSR1 and the rest,
// not only SIGINT, SIGTERM and SIGHUP); an ignored signal stays ignored. And output names of up
// to 255 bytes can be written (the temporary's name is shortened when it would be too long).
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "hillshadow/io.hpp"
#include "io/atomic_file.hpp"
#include "unit/test_io_support.hpp"

namespace hillshadow {
namespace {

namespace fs = std::filesystem;

std::vector<int> terminating_signals() {
    std::vector<int> signals = {SIGHUP,  SIGINT,  SIGQUIT, SIGTERM,   SIGPIPE, SIGALRM, SIGUSR1, SIGUSR2,
                                SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGPOLL, SIGABRT, SIGBUS,  SIGFPE,
                                SIGILL,  SIGSEGV, SIGSYS,  SIGTRAP,   SIGSTKFLT};
    for (int sig = SIGRTMIN; sig <= SIGRTMAX; ++sig) signals.push_back(sig);
    return signals;
}

TEST(SignalCleanup, EveryTerminatingSignalIsHandled) {
    int count = 0;
    const int* handled = io::cleanup_signals(count);
    const std::vector<int> list(handled, handled + count);
    for (int sig : terminating_signals())
        EXPECT_NE(std::find(list.begin(), list.end(), sig), list.end()) << strsignal(sig);
}

TEST(SignalCleanup, EachSignalRemovesPendingTemporariesAndStillKills) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    for (int sig : terminating_signals()) {
        SCOPED_TRACE(std::string(strsignal(sig)) + " (" + std::to_string(sig) + ")");
        const std::string dir = test::scratch_dir("signal_" + std::to_string(sig));
        EXPECT_EXIT(
            {
                struct rlimit no_core {};
                setrlimit(RLIMIT_CORE, &no_core);  // SIGQUIT, SIGSEGV, ...: no core file
                // GoogleTest starts death tests with SIGPROF ignored; a program starts with none.
                std::signal(sig, SIG_DFL);
                install_interrupt_cleanup();
                io::PendingOutput first(dir + "/result.tif");
                io::PendingOutput second(dir + "/other.exr");
                std::ofstream(dir + "/marker") << first.temp_path() << "\n" << second.temp_path() << "\n";
                std::raise(sig);
                std::exit(0);  // not reached
            },
            ::testing::KilledBySignal(sig), "");
        EXPECT_EQ(test::files_in(dir), std::vector<std::string>{"marker"});
    }
}

TEST(SignalCleanup, AnIgnoredSignalStaysIgnored) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const std::string dir = test::scratch_dir("signal_ignored");
    EXPECT_EXIT(
        {
            std::signal(SIGXFSZ, SIG_IGN);  // as `trap '' XFSZ`: writes past ulimit -f fail with EFBIG
            install_interrupt_cleanup();
            io::PendingOutput pending(dir + "/result.tif");
            std::raise(SIGXFSZ);
            std::exit(fs::exists(pending.temp_path()) ? 7 : 8);
        },
        ::testing::ExitedWithCode(7), "");
}

TEST(LongNames, OutputNamesUpTo255BytesAreWritten) {
    const std::string dir = test::scratch_dir("long_names");
    const OutputRaster heights = OutputRaster::floats(4, 3, std::vector<float>(12, 1.0f));
    for (std::size_t length : {240u, 243u, 244u, 250u, 255u}) {
        for (const char* ext : {".tif", ".exr"}) {  // (PNG is UInt8, which read_dem does not read)
            const std::string name = std::string(length - std::strlen(ext), 'n') + ext;
            SCOPED_TRACE(std::to_string(length) + ext);
            write_raster(dir + "/" + name, heights, Georef{}, WriteOptions{});
            EXPECT_EQ(test::files_in(dir), std::vector<std::string>{name});
            EXPECT_EQ(read_dem(dir + "/" + name).heights, std::vector<float>(12, 1.0f));
            fs::remove(dir + "/" + name);
        }
        const std::string png = std::string(length - 4, 'p') + ".png";
        write_raster(dir + "/" + png, OutputRaster::bytes(4, 3, {std::vector<std::uint8_t>(12, 1)}, 255), Georef{},
                     WriteOptions{});
        EXPECT_EQ(test::files_in(dir), std::vector<std::string>{png});
        fs::remove(dir + "/" + png);
    }
}

TEST(LongNames, ATooLongTemporaryNameIsShortenedAndStaysHiddenBesideTheTarget) {
    const std::string dir = test::scratch_dir("long_temp");
    const std::string target = dir + "/" + std::string(251, 'x') + ".tif";
    io::PendingOutput pending(target);
    const fs::path temp(pending.temp_path());
    EXPECT_EQ(temp.parent_path(), fs::path(dir));
    EXPECT_EQ(temp.filename().string().rfind(".tmp.", 0), 0u) << temp;
    EXPECT_EQ(temp.extension(), ".tif");
    EXPECT_TRUE(fs::exists(temp));
    // A short name keeps the usual scheme.
    io::PendingOutput usual(dir + "/short.tif");
    EXPECT_EQ(fs::path(usual.temp_path()).filename().string().rfind(".short.tmp.", 0), 0u);
}

}  // namespace
}  // namespace hillshadow
