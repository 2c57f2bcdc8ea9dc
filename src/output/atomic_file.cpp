#include "trackline/output/atomic_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <new>
#include <sstream>
#include <streambuf>
#include <system_error>
#include <utility>

namespace trackline::io {
namespace fs = std::filesystem;

namespace {

// ---- what the interrupt handler cleans up ----------------------------------------------------
// Fixed arrays of atomics, so that the handler reads them without locks or allocation. A slot
// of a temporary owns a PATH_MAX buffer, allocated at its first use and never freed, so a
// handler that races an unregistration on another thread still reads a valid C string (at
// worst the name of a temporary that is already gone).

/// Temporaries of live batches: 1024 at once (reproduce has about 40).
constexpr std::size_t kTemporarySlots = 1024;
/// 0 free, 1 being filled, 2 live (the handler unlinks it).
std::array<std::atomic<int>, kTemporarySlots> temporary_state{};
std::array<char*, kTemporarySlots> temporary_name{};

/// Process groups of running gnuplots; 0 is a free slot.
constexpr std::size_t kChildSlots = 64;
std::array<std::atomic<int>, kChildSlots> child_group{};

/// The slot now holding `path`, or -1 if the path is too long or every slot is taken (the
/// temporary is then still removed by the batch, only not by the interrupt handler).
int register_temporary(const fs::path& path) noexcept {
  const std::string& name = path.native();
  if (name.size() >= PATH_MAX) return -1;
  for (std::size_t i = 0; i < kTemporarySlots; ++i) {
    int expected = 0;
    if (!temporary_state[i].compare_exchange_strong(expected, 1)) continue;
    if (temporary_name[i] == nullptr) {
      temporary_name[i] = new (std::nothrow) char[PATH_MAX];
      if (temporary_name[i] == nullptr) {
        temporary_state[i] = 0;
        return -1;
      }
    }
    std::memcpy(temporary_name[i], name.c_str(), name.size() + 1);
    temporary_state[i] = 2;
    return static_cast<int>(i);
  }
  return -1;
}

void unregister_temporary(int slot) noexcept {
  if (slot >= 0) temporary_state[static_cast<std::size_t>(slot)] = 0;
}

/// Directories this process holds (claim_output_directory): their descriptors stay open to
/// exit, which keeps the flock.
struct HeldDirectory {
  dev_t device;
  ino_t inode;
};
std::mutex held_mutex;
std::vector<HeldDirectory> held_directories;

/// The pid holding a flock on (device, inode) per /proc/locks, or 0 if it cannot be told.
long lock_holder(dev_t device, ino_t inode) {
  std::ifstream locks("/proc/locks");
  std::string line;
  // "1: FLOCK  ADVISORY  WRITE 1234 08:01:5678 0 EOF"
  while (std::getline(locks, line)) {
    std::istringstream fields(line);
    std::string number, type, advisory, mode, id;
    long pid = 0;
    if (!(fields >> number >> type)) continue;
    if (type == "->") fields >> type;  // a blocked waiter
    if (!(fields >> advisory >> mode >> pid >> id) || type != "FLOCK") continue;
    unsigned major_number = 0, minor_number = 0;
    unsigned long long inode_number = 0;
    if (std::sscanf(id.c_str(), "%x:%x:%llu", &major_number, &minor_number, &inode_number) != 3) continue;
    if (inode_number == inode && major_number == major(device) && minor_number == minor(device)) return pid;
  }
  return 0;
}

[[noreturn]] void throw_write_error(const fs::path& file, const std::string& what, const fs::path& temporary,
                                    int error) {
  throw OutputError(OutputError::Kind::write, "cannot write " + file.string() + ": " + what + " " +
                                                  temporary.filename().string() + ": " + std::strerror(error));
}

void remove_quietly(const fs::path& path) noexcept {
  std::error_code ignored;
  fs::remove(path, ignored);
}

/// Removes a temporary on every path out of `write_whole` but success.
struct RemoveUnlessKept {
  const fs::path& path;
  bool keep = false;
  ~RemoveUnlessKept() {
    if (!keep) remove_quietly(path);
  }
};

/// Closes a descriptor on every path out of `write_whole`.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

/// What is at `path` (lstat), for a message: "a symbolic link", "a directory", ...
std::string what_is_at(const struct stat& info) {
  if (S_ISLNK(info.st_mode)) return "a symbolic link";
  if (S_ISDIR(info.st_mode)) return "a directory";
  if (!S_ISREG(info.st_mode)) return "something other than a regular file";
  if (info.st_uid != ::geteuid()) return "a file of another user";
  return "a file with other hard links";
}

/// Creates `path`, the temporary of `final_path`, exclusively: O_CREAT | O_EXCL | O_NOFOLLOW,
/// so that nothing planted at the predictable name (a symlink to a victim's file, a hard
/// link, a FIFO) is ever followed or written through. A leftover of an earlier trackline
/// with this pid (killed by SIGKILL: a regular file of this user with no other link) is
/// removed and the name created afresh; anything else there is refused. Sets `device` and
/// `inode` to the new file's.
/// @return the descriptor, open for writing.
/// @throws OutputError (write) naming the file and what is in the way.
int create_temporary(const fs::path& final_path, const fs::path& path, unsigned long long& device,
                     unsigned long long& inode) {
  constexpr int flags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  int fd = ::open(path.c_str(), flags, 0666);
  if (fd < 0 && errno == EEXIST) {
    struct stat info {};
    if (::lstat(path.c_str(), &info) == 0) {
      if (!(S_ISREG(info.st_mode) && info.st_uid == ::geteuid() && info.st_nlink == 1)) {
        throw OutputError(OutputError::Kind::write, "cannot write " + final_path.string() + ": its temporary name " +
                                                        path.string() + " is taken by " + what_is_at(info) +
                                                        ", which trackline does not follow or replace; remove it");
      }
      if (::unlink(path.c_str()) != 0 && errno != ENOENT)
        throw_write_error(final_path, "removing old temporary", path, errno);
    }
    fd = ::open(path.c_str(), flags, 0666);
  }
  if (fd < 0) throw_write_error(final_path, "creating temporary", path, errno);
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    const int error = errno;
    ::close(fd);
    ::unlink(path.c_str());
    throw_write_error(final_path, "creating temporary", path, error);
  }
  device = info.st_dev;
  inode = info.st_ino;
  return fd;
}

/// Refuses `file` if it is an input of the command (register_input).
void check_not_input(const fs::path& file) {
  const std::string input = input_named(file);
  if (input.empty()) return;
  throw OutputError(OutputError::Kind::input, "refusing to write " + file.string() + ": it is the command's input " +
                                                  input + "; choose another --out (nothing was written)");
}

/// Writes `content` to `path`, the temporary of `final_path` (named in messages).
void write_whole(const fs::path& final_path, const fs::path& path, std::string_view content, unsigned long long& device,
                 unsigned long long& inode) {
  Descriptor file{create_temporary(final_path, path, device, inode)};
  // Only once it is trackline's own: a name that was taken is never removed here.
  RemoveUnlessKept guard{path};
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(file.fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_write_error(final_path, "writing temporary", path, errno);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // Without fsync a crash after the rename can leave an empty file under the final name on
  // file systems that delay allocation; the rename must publish data that is on disk.
  if (::fsync(file.fd) != 0 && errno != EINVAL) throw_write_error(final_path, "flushing temporary", path, errno);
  const int fd = file.fd;
  file.fd = -1;
  if (::close(fd) != 0) throw_write_error(final_path, "closing temporary", path, errno);
  guard.keep = true;
}

}  // namespace

/// A std::streambuf over the descriptor of a temporary, with a fixed buffer: the stream
/// `open()` returns. Its first write(2) error is kept (errno) for `finish()` to report; the
/// failed overflow makes the ostream set badbit, so later writes cost one check each.
/// Destroying it closes the descriptor without flushing: unfinished content is abandoned.
class OutputBatch::StreamedFile final : public std::streambuf {
 public:
  /// Creates `temporary`, the temporary of `final_path` (create_temporary), and sets `device`
  /// and `inode` to its.
  /// @throws OutputError (write) if it cannot be created.
  StreamedFile(const fs::path& final_path, const fs::path& temporary, unsigned long long& device,
               unsigned long long& inode)
      : final_path_(final_path),
        temporary_(temporary),
        buffer_(std::make_unique<char[]>(buffer_size)),
        fd_(create_temporary(final_path, temporary, device, inode)) {
    setp(buffer_.get(), buffer_.get() + buffer_size);
  }
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;
  ~StreamedFile() override {
    if (fd_ >= 0) ::close(fd_);
  }

  std::ostream& stream() noexcept { return stream_; }

  /// Writes what is buffered, then fsyncs and closes the temporary (the same guarantee as
  /// `write_whole`: the rename must publish data that is on disk).
  /// @throws OutputError (write) naming the final file if any write so far failed.
  void finish() {
    stream_.flush();
    if (error_ != 0) throw_write_error(final_path_, "writing temporary", temporary_, error_);
    // badbit without a write error: a caller's own misuse of the stream; still not whole.
    if (!stream_) throw_write_error(final_path_, "writing temporary", temporary_, EIO);
    if (::fsync(fd_) != 0 && errno != EINVAL) throw_write_error(final_path_, "flushing temporary", temporary_, errno);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw_write_error(final_path_, "closing temporary", temporary_, errno);
  }

 protected:
  int_type overflow(int_type ch) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }

  int sync() override { return drain() ? 0 : -1; }

 private:
  /// 64 KiB: a few hundred trajectory rows per write(2).
  static constexpr std::size_t buffer_size = std::size_t{1} << 16;

  /// Writes the put area to the descriptor and empties it. False (and `error_` set) on the
  /// first failure and on every call after it.
  bool drain() noexcept {
    if (error_ != 0 || fd_ < 0) {
      if (error_ == 0) error_ = EBADF;
      return false;
    }
    const char* data = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t n = ::write(fd_, data, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      data += n;
      left -= static_cast<std::size_t>(n);
    }
    setp(buffer_.get(), buffer_.get() + buffer_size);
    return true;
  }

  fs::path final_path_;
  fs::path temporary_;
  std::unique_ptr<char[]> buffer_;
  int fd_;
  int error_ = 0;  // errno of the first failed write(2), 0 while none has failed
  std::ostream stream_{this};
};

OutputBatch::Entry::Entry(fs::path final_name, fs::path temporary_name, std::unique_ptr<StreamedFile> streamed) noexcept
    : final_path(std::move(final_name)),
      temporary(std::move(temporary_name)),
      stream(std::move(streamed)),
      slot(register_temporary(temporary)) {}
OutputBatch::Entry::Entry(Entry&& other) noexcept
    : final_path(std::move(other.final_path)),
      temporary(std::move(other.temporary)),
      stream(std::move(other.stream)),
      slot(std::exchange(other.slot, -1)),
      device(other.device),
      inode(other.inode),
      reserved(other.reserved) {}
OutputBatch::Entry& OutputBatch::Entry::operator=(Entry&& other) noexcept {
  if (this != &other) {
    unregister_temporary(slot);
    final_path = std::move(other.final_path);
    temporary = std::move(other.temporary);
    stream = std::move(other.stream);
    slot = std::exchange(other.slot, -1);
    device = other.device;
    inode = other.inode;
    reserved = other.reserved;
  }
  return *this;
}
OutputBatch::Entry::~Entry() { unregister_temporary(slot); }

InterruptsBlocked::InterruptsBlocked() noexcept {
  sigset_t blocked;
  sigemptyset(&blocked);
  for (int s : interrupt_signals) sigaddset(&blocked, s);
  pthread_sigmask(SIG_BLOCK, &blocked, &saved_);
}
InterruptsBlocked::~InterruptsBlocked() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

void clean_up_after_interrupt() noexcept {
  const int saved_errno = errno;
  // gnuplot first, so that it cannot recreate a temporary after it is unlinked.
  for (std::atomic<int>& group : child_group) {
    const int g = group.load();
    if (g > 0) ::kill(-g, SIGKILL);
  }
  for (std::size_t i = 0; i < kTemporarySlots; ++i)
    if (temporary_state[i].load() == 2) ::unlink(temporary_name[i]);
  errno = saved_errno;
}

bool register_child_group(int group) noexcept {
  for (std::atomic<int>& slot : child_group) {
    int expected = 0;
    if (slot.compare_exchange_strong(expected, group)) return true;
  }
  return false;
}

void unregister_child_group(int group) noexcept {
  for (std::atomic<int>& slot : child_group) {
    int expected = group;
    if (slot.compare_exchange_strong(expected, 0)) return;
  }
}

void claim_output_directory(const fs::path& dir) {
  ensure_directory(dir);
  // access(2) asks with the real ids, as the kernel will when the temporaries are created;
  // root passes, but root can also write (a read-only mount fails with EROFS for root too).
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw OutputError(OutputError::Kind::create,
                      "cannot write into output directory " + dir.string() + ": " + std::strerror(errno));
  }
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    throw OutputError(OutputError::Kind::create,
                      "cannot open output directory " + dir.string() + ": " + std::strerror(errno));
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    const int error = errno;
    ::close(fd);
    throw OutputError(OutputError::Kind::create, "cannot open output directory " + dir.string() + ": " + std::strerror(error));
  }
  const std::lock_guard<std::mutex> guard(held_mutex);
  for (const HeldDirectory& held : held_directories) {
    // A second flock on a new descriptor would conflict with this process's own.
    if (held.device == info.st_dev && held.inode == info.st_ino) {
      ::close(fd);
      return;
    }
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK) {
      const long pid = lock_holder(info.st_dev, info.st_ino);
      throw OutputError(OutputError::Kind::in_use,
                        dir.string() + " is in use by another trackline" +
                            (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                            "; wait for it to finish or choose another --out");
    }
    // A file system without flock (some network mounts): no lock, but no reason to refuse.
    if (error != ENOLCK && error != EOPNOTSUPP && error != EINVAL)
      throw OutputError(OutputError::Kind::create,
                        "cannot lock output directory " + dir.string() + ": " + std::strerror(error));
    return;
  }
  held_directories.push_back({info.st_dev, info.st_ino});  // fd stays open to exit: the lock
}

void ensure_directory(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    throw OutputError(OutputError::Kind::create,
                      "cannot create output directory " + dir.string() + ": " + error.message());
  }
  // create_directories succeeds silently on an existing non-directory in some versions.
  if (!fs::is_directory(dir, error)) {
    throw OutputError(OutputError::Kind::create,
                      "cannot create output directory " + dir.string() + ": it exists and is not a directory");
  }
}

namespace {

/// The command's inputs (register_input) and the notes of output_notes().
struct Input {
  dev_t device;
  ino_t inode;
  std::string name;
};
std::mutex inputs_mutex;
std::vector<Input> inputs;
std::mutex notes_mutex;
std::vector<std::string> notes;

}  // namespace

void register_input(const fs::path& file) noexcept {
  struct stat info {};
  if (::stat(file.c_str(), &info) != 0) return;
  try {
    const std::lock_guard<std::mutex> guard(inputs_mutex);
    for (const Input& input : inputs)
      if (input.device == info.st_dev && input.inode == info.st_ino) return;
    inputs.push_back({info.st_dev, info.st_ino, file.string()});
  } catch (...) {
    // Out of memory: the input is not protected, but nothing else is at stake here.
  }
}

std::string input_named(const fs::path& file) {
  struct stat info {};
  if (::stat(file.c_str(), &info) != 0) return {};
  const std::lock_guard<std::mutex> guard(inputs_mutex);
  for (const Input& input : inputs)
    if (input.device == info.st_dev && input.inode == info.st_ino) return input.name;
  return {};
}

std::vector<std::string> output_notes() {
  const std::lock_guard<std::mutex> guard(notes_mutex);
  return notes;
}

void add_output_note(std::string note) {
  const std::lock_guard<std::mutex> guard(notes_mutex);
  notes.push_back(std::move(note));
}

int open_parent_below(const fs::path& dir, const fs::path& relative) noexcept {
  if (relative.empty() || relative.has_root_path()) return -1;
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return -1;
  const fs::path leaf = relative.filename();
  if (leaf.empty() || leaf == "." || leaf == "..") {
    ::close(fd);
    return -1;
  }
  for (auto part = relative.begin(); part != relative.end(); ++part) {
    if (std::next(part) == relative.end()) break;  // the leaf: the caller's
    if (part->empty() || *part == "." || *part == "..") {
      ::close(fd);
      return -1;
    }
    const int next = ::openat(fd, part->c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    ::close(fd);
    if (next < 0) return -1;
    fd = next;
  }
  return fd;
}

fs::path temporary_path(const fs::path& file) {
  return file.parent_path() / ("." + file.filename().string() + ".tmp." + std::to_string(::getpid()));
}

OutputBatch::OutputBatch() = default;
OutputBatch::~OutputBatch() { discard(); }

void OutputBatch::write(const fs::path& file, std::string_view content) {
  check_not_input(file);
  Entry entry{file, temporary_path(file)};
  write_whole(entry.final_path, entry.temporary, content, entry.device, entry.inode);
  pending_.push_back(std::move(entry));
}

std::ostream& OutputBatch::open(const fs::path& file) {
  check_not_input(file);
  // Registered with the interrupt handler before the temporary is created, so that no
  // signal finds it on disk and unknown to the handler.
  Entry& entry = pending_.emplace_back(file, temporary_path(file));
  try {
    entry.stream = std::make_unique<StreamedFile>(entry.final_path, entry.temporary, entry.device, entry.inode);
  } catch (...) {
    pending_.pop_back();
    throw;
  }
  return entry.stream->stream();
}

fs::path OutputBatch::reserve(const fs::path& file) {
  check_not_input(file);
  Entry& entry = pending_.emplace_back(file, temporary_path(file));
  try {
    Descriptor created{create_temporary(entry.final_path, entry.temporary, entry.device, entry.inode)};
  } catch (...) {
    pending_.pop_back();
    throw;
  }
  entry.reserved = true;
  return entry.temporary;
}

std::vector<OutputBatch::File> OutputBatch::finish_streams() {
  std::vector<File> files;
  files.reserve(pending_.size());
  for (Entry& e : pending_) {
    if (e.stream) {
      e.stream->finish();
      e.stream.reset();
    }
    // lstat: the temporary must still be the regular file trackline created, not a link or
    // file put at its name since (whose content would be hashed and published).
    struct stat info {};
    const bool exists = ::lstat(e.temporary.c_str(), &info) == 0;
    const bool same = exists && S_ISREG(info.st_mode) && static_cast<unsigned long long>(info.st_dev) == e.device &&
                      static_cast<unsigned long long>(info.st_ino) == e.inode;
    if (!same || (e.reserved && info.st_size == 0)) {
      throw OutputError(OutputError::Kind::write, "cannot write " + e.final_path.string() + ": its temporary " +
                                                      e.temporary.string() +
                                                      (!exists || same ? " was not written" : " was replaced"));
    }
    files.push_back({e.final_path, e.temporary});
  }
  return files;
}

void OutputBatch::forget(const fs::path& file) noexcept {
  for (auto it = pending_.begin(); it != pending_.end(); ++it) {
    if (it->final_path != file) continue;
    it->stream.reset();
    remove_quietly(it->temporary);
    pending_.erase(it);
    return;
  }
}

void OutputBatch::remove_at_commit(StaleFile file) { stale_.push_back(std::move(file)); }

namespace {

/// Removes `file` if it is still the one verified (StaleFile) and no input; else a note.
void remove_stale(const StaleFile& file) noexcept {
  try {
    const std::string shown = (file.dir / file.relative).string();
    const Descriptor parent{open_parent_below(file.dir, file.relative)};
    const std::string leaf = file.relative.filename().string();
    struct stat info {};
    if (parent.fd < 0 || ::fstatat(parent.fd, leaf.c_str(), &info, AT_SYMLINK_NOFOLLOW) != 0) return;  // gone
    const long long modified = static_cast<long long>(info.st_mtim.tv_sec) * 1000000000LL + info.st_mtim.tv_nsec;
    if (!S_ISREG(info.st_mode) || static_cast<unsigned long long>(info.st_dev) != file.device ||
        static_cast<unsigned long long>(info.st_ino) != file.inode || info.st_size != file.bytes ||
        modified != file.modified_ns) {
      add_output_note("kept " + shown + " of the previous run: it changed after it was checked");
      return;
    }
    if (!input_named(file.dir / file.relative).empty()) {
      add_output_note("kept " + shown + " of the previous run: it is an input of this command");
      return;
    }
    ::unlinkat(parent.fd, leaf.c_str(), 0);
  } catch (...) {
    // Out of memory for a note: the file is kept, which is always safe.
  }
}

}  // namespace

std::vector<fs::path> OutputBatch::commit() {
  (void)finish_streams();
  for (const Entry& e : pending_) {
    check_not_input(e.final_path);
    std::error_code error;
    const fs::file_status target = fs::symlink_status(e.final_path, error);
    if (fs::exists(target) && !fs::is_regular_file(target)) {
      throw OutputError(OutputError::Kind::write,
                        "cannot write " + e.final_path.string() + ": it exists and is not a regular file");
    }
  }
  std::vector<fs::path> committed;
  committed.reserve(pending_.size());
  // From the first rename to the last removal an interrupt waits: the directory holds either
  // the previous run's files or this one's, never a mixture.
  const InterruptsBlocked quiet;
  for (const Entry& e : pending_) {
    std::error_code error;
    fs::rename(e.temporary, e.final_path, error);
    if (error) {
      const std::string message =
          "cannot rename " + e.temporary.string() + " to " + e.final_path.string() + ": " + error.message();
      // Forget the entries already renamed: they are whole files now and must stay.
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(committed.size()));
      throw OutputError(OutputError::Kind::write, message);
    }
    committed.push_back(e.final_path);
  }
  pending_.clear();
  for (const StaleFile& file : stale_) remove_stale(file);
  stale_.clear();
  return committed;
}

void OutputBatch::discard() noexcept {
  for (Entry& e : pending_) {
    e.stream.reset();  // closes the descriptor; the content is abandoned
    remove_quietly(e.temporary);
  }
  pending_.clear();
  stale_.clear();
}

}  // namespace trackline::io
