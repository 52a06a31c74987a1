#include "swarmbuild/output/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace swarmbuild::output {

InputText read_input_file(const std::string& path, std::uint64_t max_bytes) {
  InputText in;
  const auto refuse = [&](std::string problem) {
    in.text.clear();
    in.problem = std::move(problem);
    return in;
  };
  if (path.find('\0') != std::string::npos) return refuse("cannot read: the file name holds a NUL byte");
  // open without blocking, so that a FIFO with no writer does not wait for one, then look at
  // what was opened (not at the name again, which could have changed in between)
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) return refuse(std::string("cannot read: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return refuse(std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return refuse(std::string("cannot read: ") + std::strerror(EISDIR));
  if (!S_ISREG(st.st_mode)) return refuse("cannot read: not a regular file (a FIFO, a device or a socket)");
  const auto too_large = [&] {
    return refuse("file is larger than the limit of " + std::to_string(max_bytes) + " bytes");
  };
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) return too_large();
  // a regular file never blocks; read to its end, which may have grown since fstat
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      return refuse(std::string("cannot read: ") + std::strerror(errno));
    }
    if (n == 0) break;
    if (in.text.size() + static_cast<std::size_t>(n) > max_bytes) return too_large();
    in.text.append(buffer, static_cast<std::size_t>(n));
  }
  return in;
}

}  // namespace swarmbuild::output
