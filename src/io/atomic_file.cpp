#include "io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <random>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hillshadow/error.hpp"
#include "hillshadow/io.hpp"

namespace hillshadow::io {
namespace {

namespace fs = std::filesystem;

// The registry the signal handler walks. It may only touch lock-free atomics and plain char
// arrays: no allocation, no locks, nothing that a half-finished std::string could corrupt.
// Enough slots for a large OutputBatch; untouched slots cost no resident memory.
constexpr int kSlots = 1024;
constexpr std::size_t kPathMax = 4096;
enum SlotState : int { kFree = 0, kFilling = 1, kPending = 2 };
char g_paths[kSlots][kPathMax];
std::atomic<int> g_state[kSlots];
static_assert(std::atomic<int>::is_always_lock_free);

// Asynchronous signals whose default action terminates the process (signal(7)). They are
// blocked while a temporary file is created, so that it is never on disk unregistered.
constexpr int kAsyncSignals[] = {SIGHUP,  SIGINT,  SIGQUIT,   SIGTERM,  SIGPIPE, SIGALRM,
                                 SIGUSR1, SIGUSR2, SIGXCPU,   SIGXFSZ,  SIGVTALRM, SIGPROF,
                                 SIGPOLL, SIGSTKFLT};
// Faults (and abort()): handled too, but never blocked.
constexpr int kFaultSignals[] = {SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGSEGV, SIGSYS, SIGTRAP};

struct SignalList {
    int signals[96];
    int count = 0;
    SignalList() {
        for (int sig : kAsyncSignals) signals[count++] = sig;
        // The real-time signals terminate by default too (glibc keeps the lowest few for itself).
        for (int sig = SIGRTMIN; sig <= SIGRTMAX; ++sig) signals[count++] = sig;
        for (int sig : kFaultSignals) signals[count++] = sig;
    }
};

const SignalList& signal_list() {
    static const SignalList list;
    return list;
}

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

// Blocks the asynchronous cleanup signals for the lifetime of the object.
class CleanupSignalsBlocked {
public:
    CleanupSignalsBlocked() {
        sigset_t set;
        sigemptyset(&set);
        for (int sig : kAsyncSignals) sigaddset(&set, sig);
        for (int sig = SIGRTMIN; sig <= SIGRTMAX; ++sig) sigaddset(&set, sig);
        pthread_sigmask(SIG_BLOCK, &set, &saved_);
    }
    ~CleanupSignalsBlocked() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }
    CleanupSignalsBlocked(const CleanupSignalsBlocked&) = delete;
    CleanupSignalsBlocked& operator=(const CleanupSignalsBlocked&) = delete;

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

std::string directory_of(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? "." : parent.string();
}

std::size_t name_max_in(const std::string& dir) {
    const long limit = ::pathconf(dir.c_str(), _PC_NAME_MAX);
    return limit > 0 ? std::size_t(limit) : 255;
}

// fsync of a file by name. @return 0, or the errno of the failure.
int fsync_path(const std::string& path, int flags) {
    const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
    if (fd < 0) return errno;
    int err = ::fsync(fd) == 0 ? 0 : errno;
    if (err == EINVAL || err == EROFS) err = 0;  // a file system that cannot sync: nothing to report
    if (::close(fd) != 0 && err == 0 && errno != EINTR) err = errno;
    return err;
}

[[noreturn]] void throw_errno(const std::string& target, const std::string& what, int err) {
    throw Error(target + ": cannot write: " + what + ": " + std::strerror(err));
}

}  // namespace

std::string hidden_name_beside(const std::string& target, const std::string& tag) {
    const fs::path path(target);
    const std::string ext = path.extension().string();
    // Built by appending: GCC 12 misreports "literal" + std::string&& as overlapping memcpy.
    std::string tail = ".";
    tail += tag;
    tail += ".";
    tail += random_suffix();
    std::string name = ".";
    name += path.stem().string();
    name += tail;
    name += ext;
    if (name.size() > name_max_in(directory_of(target))) {
        name = tail;  // still hidden, still in the same directory (so rename() stays atomic)
        if (ext.size() <= 16) name += ext;
    }
    return (path.parent_path() / name).string();
}

void sync_directory_of(const std::string& path) { fsync_path(directory_of(path), O_RDONLY | O_DIRECTORY); }

const int* cleanup_signals(int& count) {
    count = signal_list().count;
    return signal_list().signals;
}

PendingOutput::PendingOutput(const std::string& target) : target_(target) {
    CleanupSignalsBlocked blocked;
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string candidate = hidden_name_beside(target, "tmp");
        // Registered before it is created: the signals are blocked in this thread only, and a
        // signal sent to the process can run its handler on another (an OpenMP worker) between
        // the file's creation and its registration, which left the temporary behind
        // (cli.signals, once under load). A handler that runs before the file exists finds
        // nothing to remove; the random name makes it someone else's file only by a 1 in 5e10
        // collision, which O_EXCL then reports.
        const int slot = register_pending(candidate);
        // 0666 lets the umask decide the final permissions, as for any newly created file.
        const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        const int err = errno;
        if (fd < 0) {
            unregister_pending(slot);
            if (err == EEXIST) continue;
            throw_errno(target, "cannot create a temporary file in '" + directory_of(target) + "'", err);
        }
        ::close(fd);
        temp_ = std::move(candidate);
        slot_ = slot;
        return;
    }
    throw Error(target + ": cannot write: no free temporary file name in '" + directory_of(target) + "'");
}

PendingOutput::~PendingOutput() {
    if (committed_ || temp_.empty()) return;
    ::unlink(temp_.c_str());
    unregister_pending(slot_);
}

void PendingOutput::verify() {
    if (verified_) return;
    // Writers that buffer may only learn of a full disk when the data reaches it.
    if (const int err = fsync_path(temp_, O_RDONLY)) throw_errno(target_, "flushing to disk", err);
    verified_ = true;
}

bool PendingOutput::rename_into_place() {
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) return false;
    committed_ = true;
    unregister_pending(slot_);
    return true;
}

void PendingOutput::commit() {
    verify();
    if (!rename_into_place()) throw_errno(target_, "rename", errno);
    sync_directory_of(target_);  // make the rename durable
}

}  // namespace hillshadow::io

namespace hillshadow {

// ---- OutputBatch ---------------------------------------------------------------------------

struct OutputBatch::State {
    std::vector<std::unique_ptr<io::PendingOutput>> outputs;
    std::vector<std::string> keys;  // a normalised path per output, to refuse duplicates
    bool committed = false;
};

namespace {

std::string batch_key(const std::string& path) {
    std::error_code ec;
    const auto canonical = std::filesystem::weakly_canonical(path, ec);
    return ec ? std::filesystem::absolute(path, ec).lexically_normal().string() : canonical.string();
}

// A hard link to an existing target, so that a failed commit can put it back.
struct Backup {
    std::string link;  // "" when the target did not exist
};

}  // namespace

OutputBatch::OutputBatch() : state_(std::make_unique<State>()) {}
OutputBatch::~OutputBatch() = default;

void OutputBatch::write_raster(const std::string& path, const OutputRaster& raster, const Georef& georef,
                               const WriteOptions& options) {
    if (state_->committed) throw Error(path + ": cannot write: the output batch is already committed");
    const std::string key = batch_key(path);
    for (const std::string& k : state_->keys)
        if (k == key) throw Error(path + ": cannot write: this output is already in the batch");
    auto pending = io::write_pending(path, raster, georef, options);
    state_->outputs.push_back(std::move(pending));
    state_->keys.push_back(key);
}

std::vector<std::string> OutputBatch::paths() const {
    std::vector<std::string> out;
    for (const auto& p : state_->outputs) out.push_back(p->target());
    return out;
}

void OutputBatch::commit() {
    if (state_->committed) throw Error("output batch: already committed");
    state_->committed = true;  // once, whether it succeeds or not
    auto& outputs = state_->outputs;
    // No signal between the first rename and the last (nor while backups exist).
    io::CleanupSignalsBlocked blocked;
    std::vector<Backup> backups(outputs.size());
    auto drop_backups = [&] {
        for (const Backup& b : backups)
            if (!b.link.empty()) ::unlink(b.link.c_str());
    };
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const std::string& target = outputs[i]->target();
        struct stat st {};
        if (::lstat(target.c_str(), &st) != 0) {
            if (errno == ENOENT) continue;
            const int err = errno;
            drop_backups();
            io::throw_errno(target, "checking the existing file", err);
        }
        if (S_ISDIR(st.st_mode)) {
            drop_backups();
            throw Error(target + ": cannot write: it is a directory");
        }
        for (int attempt = 0; attempt < 100 && backups[i].link.empty(); ++attempt) {
            const std::string link = io::hidden_name_beside(target, "old");
            if (::link(target.c_str(), link.c_str()) == 0) backups[i].link = link;
            else if (errno != EEXIST) break;
        }
        if (backups[i].link.empty()) {
            const int err = errno;
            drop_backups();
            io::throw_errno(target, "cannot keep the existing file until the batch is complete", err);
        }
    }
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        if (outputs[i]->rename_into_place()) continue;
        const int err = errno;
        // Undo the renames done so far: the earlier files come back, new names disappear.
        for (std::size_t j = 0; j < i; ++j) {
            const std::string& target = outputs[j]->target();
            if (!backups[j].link.empty()) {
                if (std::rename(backups[j].link.c_str(), target.c_str()) == 0) backups[j].link.clear();
            } else {
                ::unlink(target.c_str());
            }
        }
        drop_backups();
        for (std::size_t j = 0; j < i; ++j) io::sync_directory_of(outputs[j]->target());
        io::throw_errno(outputs[i]->target(), "rename", err);
    }
    drop_backups();
    for (const auto& output : outputs) io::sync_directory_of(output->target());
}

// ---- signals -------------------------------------------------------------------------------

void install_interrupt_cleanup() {
    int count = 0;
    const int* signals = io::cleanup_signals(count);
    for (int k = 0; k < count; ++k) {
        const int sig = signals[k];
        struct sigaction current {};
        if (sigaction(sig, nullptr, &current) != 0) continue;  // e.g. a signal glibc keeps
        if (current.sa_handler == SIG_IGN) continue;  // e.g. SIGHUP under nohup: keep ignoring
        if (current.sa_handler != SIG_DFL) continue;  // someone else's handler: leave it
        struct sigaction action {};
        action.sa_handler = io::remove_pending_and_reraise;
        sigemptyset(&action.sa_mask);
        sigaction(sig, &action, nullptr);
    }
}

}  // namespace hillshadow
