#include "io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <random>

#include <fcntl.h>
#include <unistd.h>

#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"

namespace hillshadow::io {
namespace {

namespace fs = std::filesystem;

// The registry the signal handler walks. It may only touch lock-free atomics and plain char
// arrays: no allocation, no locks, nothing that a half-finished std::string could corrupt.
constexpr int kSlots = 32;
constexpr std::size_t kPathMax = 4096;
enum SlotState : int { kFree = 0, kFilling = 1, kPending = 2 };
char g_paths[kSlots][kPathMax];
std::atomic<int> g_state[kSlots];
static_assert(std::atomic<int>::is_always_lock_free);

constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};

int register_pending(const std::string& path) {
    if (path.size() >= kPathMax) return -1;  // still written atomically, just not signal-safe
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (!g_state[i].compare_exchange_strong(expected, kFilling)) continue;
        std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
        g_state[i].store(kPending);
        return i;
    }
    return -1;
}

void unregister_pending(int slot) {
    if (slot >= 0) g_state[slot].store(kFree);
}

extern "C" void remove_pending_and_reraise(int sig) {
    const int saved_errno = errno;
    for (int i = 0; i < kSlots; ++i)
        if (g_state[i].load() == kPending) ::unlink(g_paths[i]);
    std::signal(sig, SIG_DFL);
    errno = saved_errno;
    std::raise(sig);  // delivered with the default action once this handler returns
}

// Blocks the cleanup signals for the lifetime of the object, so that a temporary file is
// never on disk without being in the registry.
class CleanupSignalsBlocked {
public:
    CleanupSignalsBlocked() {
        sigset_t set;
        sigemptyset(&set);
        for (int sig : kCleanupSignals) sigaddset(&set, sig);
        pthread_sigmask(SIG_BLOCK, &set, &saved_);
    }
    ~CleanupSignalsBlocked() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

private:
    sigset_t saved_;
};

std::string random_suffix() {
    static const char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    thread_local std::mt19937 rng{std::random_device{}()};
    std::uniform_int_distribution<int> pick(0, int(sizeof kChars) - 2);
    std::string suffix(6, ' ');
    for (char& c : suffix) c = kChars[pick(rng)];
    return suffix;
}

std::string temp_name_for(const fs::path& target) {
    // Built by appending: GCC 12 misreports "literal" + std::string&& as overlapping memcpy.
    std::string name = ".";
    name += target.stem().string();
    name += ".tmp.";
    name += random_suffix();
    name += target.extension().string();
    return (target.parent_path() / name).string();
}

std::string directory_of(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? "." : parent.string();
}

void fsync_path(const std::string& path, int flags) {
    const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

[[noreturn]] void throw_errno(const std::string& target, const std::string& what) {
    throw Error(target + ": cannot write: " + what + ": " + std::strerror(errno));
}

}  // namespace

PendingOutput::PendingOutput(const std::string& target) : target_(target) {
    CleanupSignalsBlocked blocked;
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string candidate = temp_name_for(target);
        // 0666 lets the umask decide the final permissions, as for any newly created file.
        const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno == EEXIST) continue;
        if (fd < 0)
            throw_errno(target, "cannot create a temporary file in '" + directory_of(target) + "'");
        ::close(fd);
        temp_ = std::move(candidate);
        slot_ = register_pending(temp_);
        return;
    }
    throw Error(target + ": cannot write: no free temporary file name in '" + directory_of(target) + "'");
}

PendingOutput::~PendingOutput() {
    if (committed_ || temp_.empty()) return;
    ::unlink(temp_.c_str());
    unregister_pending(slot_);
}

void PendingOutput::commit() {
    fsync_path(temp_, O_RDONLY);
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) throw_errno(target_, "rename");
    committed_ = true;
    unregister_pending(slot_);
    fsync_path(directory_of(target_), O_RDONLY | O_DIRECTORY);  // make the rename durable
}

}  // namespace hillshadow::io

namespace hillshadow {

void install_interrupt_cleanup() {
    for (int sig : io::kCleanupSignals) {
        struct sigaction current {};
        sigaction(sig, nullptr, &current);
        if (current.sa_handler == SIG_IGN) continue;  // e.g. SIGHUP under nohup: keep ignoring
        struct sigaction action {};
        action.sa_handler = io::remove_pending_and_reraise;
        sigemptyset(&action.sa_mask);
        sigaction(sig, &action, nullptr);
    }
}

}  // namespace hillshadow
