#include "trackline/output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <streambuf>
#include <system_error>

namespace trackline::io {
namespace fs = std::filesystem;

namespace {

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

/// Writes `content` to `path`, the temporary of `final_path` (named in messages).
void write_whole(const fs::path& final_path, const fs::path& path, std::string_view content) {
  RemoveUnlessKept guard{path};
  Descriptor file{::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666)};
  if (file.fd < 0) throw_write_error(final_path, "creating temporary", path, errno);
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
  /// Creates (truncates) `temporary`, the temporary of `final_path`.
  /// @throws OutputError (write) if it cannot be created.
  StreamedFile(const fs::path& final_path, const fs::path& temporary)
      : final_path_(final_path),
        temporary_(temporary),
        buffer_(std::make_unique<char[]>(buffer_size)),
        fd_(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666)) {
    if (fd_ < 0) throw_write_error(final_path_, "creating temporary", temporary_, errno);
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
    : final_path(std::move(final_name)), temporary(std::move(temporary_name)), stream(std::move(streamed)) {}
OutputBatch::Entry::Entry(Entry&&) noexcept = default;
OutputBatch::Entry& OutputBatch::Entry::operator=(Entry&&) noexcept = default;
OutputBatch::Entry::~Entry() = default;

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

fs::path temporary_path(const fs::path& file) {
  return file.parent_path() / ("." + file.filename().string() + ".tmp." + std::to_string(::getpid()));
}

OutputBatch::OutputBatch() = default;
OutputBatch::~OutputBatch() { discard(); }

void OutputBatch::write(const fs::path& file, std::string_view content) {
  Entry entry{file, temporary_path(file)};
  write_whole(entry.final_path, entry.temporary, content);
  pending_.push_back(std::move(entry));
}

std::ostream& OutputBatch::open(const fs::path& file) {
  // Room first, so that once the temporary exists, registering it cannot fail and leave
  // it behind unregistered.
  pending_.reserve(pending_.size() + 1);
  fs::path temporary = temporary_path(file);
  auto streamed = std::make_unique<StreamedFile>(file, temporary);
  std::ostream& stream = streamed->stream();
  pending_.emplace_back(file, std::move(temporary), std::move(streamed));
  return stream;
}

fs::path OutputBatch::reserve(const fs::path& file) {
  pending_.push_back(Entry{file, temporary_path(file)});
  return pending_.back().temporary;
}

std::vector<OutputBatch::File> OutputBatch::finish_streams() {
  std::vector<File> files;
  files.reserve(pending_.size());
  for (Entry& e : pending_) {
    if (e.stream) {
      e.stream->finish();
      e.stream.reset();
    }
    files.push_back({e.final_path, e.temporary});
  }
  return files;
}

std::vector<fs::path> OutputBatch::commit() {
  (void)finish_streams();
  for (const Entry& e : pending_) {
    std::error_code error;
    if (!fs::is_regular_file(e.temporary, error)) {
      throw OutputError(OutputError::Kind::write, "cannot write " + e.final_path.string() + ": its temporary " +
                                                      e.temporary.string() + " was not written");
    }
    const fs::file_status target = fs::symlink_status(e.final_path, error);
    if (fs::exists(target) && !fs::is_regular_file(target)) {
      throw OutputError(OutputError::Kind::write,
                        "cannot write " + e.final_path.string() + ": it exists and is not a regular file");
    }
  }
  std::vector<fs::path> committed;
  committed.reserve(pending_.size());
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
  return committed;
}

void OutputBatch::discard() noexcept {
  for (Entry& e : pending_) {
    e.stream.reset();  // closes the descriptor; the content is abandoned
    remove_quietly(e.temporary);
  }
  pending_.clear();
}

}  // namespace trackline::io
