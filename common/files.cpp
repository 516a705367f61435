#include <gfo/common/files.hpp>

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <system_error>

namespace gfo {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const char* what,
                       const std::string& reason) {
  throw std::runtime_error(file.string() + ": cannot be " + what + ": " + reason);
}

[[noreturn]] void fail(const std::filesystem::path& file, const char* what, int error) {
  fail(file, what, std::system_category().message(error));
}

// A file descriptor closed on every path out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  // Closes now; returns 0 or the errno of close (where a delayed write error shows).
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result == 0 ? 0 : errno;
  }

 private:
  int fd_;
};

// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread while it lives: a handler that ends
// the program then runs after the write, never in the middle of it.
class SignalBlock {
 public:
  SignalBlock() {
    sigset_t blocked;
    sigemptyset(&blocked);
    for (const int signal : {SIGINT, SIGTERM, SIGHUP})
      sigaddset(&blocked, signal);
    pthread_sigmask(SIG_BLOCK, &blocked, &previous_);
  }
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;
  ~SignalBlock() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

 private:
  sigset_t previous_;
};

}  // namespace

void write_file_atomically(const std::filesystem::path& file, std::string_view contents) {
  std::filesystem::path temporary = file;
  temporary += ".tmp-" + std::to_string(::getpid());
  const auto remove_temporary = [&] {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
  };
  const SignalBlock block;  // declared first: unblocked only after the temporary is gone
  Descriptor out(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666));
  if (out.get() < 0) fail(file, "written", errno);
  for (std::size_t done = 0; done < contents.size();) {
    const ssize_t n = ::write(out.get(), contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      remove_temporary();
      fail(file, "written", error);
    }
    done += static_cast<std::size_t>(n);
  }
  if (const int error = out.close()) {
    remove_temporary();
    fail(file, "written", error);
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    remove_temporary();
    fail(file, "replaced", error.message());
  }
}

std::string read_file(const std::filesystem::path& file) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever. It does
  // nothing to a regular file's reads.
  Descriptor in(::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  if (in.get() < 0) fail(file, "read", errno);
  struct stat status {};
  if (::fstat(in.get(), &status) != 0) fail(file, "read", errno);
  if (!S_ISREG(status.st_mode))
    fail(file, "read",
         std::string(S_ISDIR(status.st_mode)    ? "it is a folder"
                     : S_ISFIFO(status.st_mode) ? "it is a FIFO"
                                                : "it is a device or socket") +
             "; expected a regular file");
  std::string text;
  char buffer[1 << 16];
  for (;;) {  // to the end, not to the size stat gives: /proc files report 0
    const ssize_t n = ::read(in.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(file, "read", errno);
    if (n == 0) return text;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kMaxReadBytes)
      fail(file, "read",
           "it is larger than " + std::to_string(kMaxReadBytes >> 30) +
               " GiB, the most gfobench reads of one file");
  }
}

}  // namespace gfo
