#include "rover_turn_assist/common/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/file.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::common
{
namespace
{
std::string errnoText(const std::string& what, const std::string& path)
{
  return what + " '" + path + "': " + std::strerror(errno);
}

speed_t toSpeed(int baud_bps)
{
  switch (baud_bps)
  {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    default: return B0;
  }
}

void makeRaw(int fd, speed_t speed, const std::string& path)
{
  termios tio{};
  if (tcgetattr(fd, &tio) != 0)
    throw IoError(errnoText("tcgetattr", path));
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (speed != B0)
    cfsetspeed(&tio, speed);
  if (tcsetattr(fd, TCSANOW, &tio) != 0)
    throw IoError(errnoText("tcsetattr", path));
}
}  // namespace

bool SerialPort::isSupportedBaud(int baud_bps) { return toSpeed(baud_bps) != B0; }

SerialPort::SerialPort(const std::string& path, int baud_bps) : path_(path)
{
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0)
    throw IoError(errnoText("cannot open serial port", path));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
  {
    const std::string msg = errnoText("serial port is in use (see lsof)", path);
    ::close(fd_);
    fd_ = -1;
    throw IoError(msg);
  }
  try
  {
    makeRaw(fd_, toSpeed(baud_bps), path);
  }
  catch (...)
  {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
  tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort()
{
  if (fd_ >= 0)
    ::close(fd_);
}

void SerialPort::write(std::string_view bytes)
{
  std::size_t done = 0;
  while (done < bytes.size())
  {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0)
    {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0 && errno == EAGAIN)
    {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 1000) <= 0 || (p.revents & (POLLERR | POLLHUP | POLLNVAL)))
        throw IoError("write to '" + path_ + "' timed out or the device hung up");
      continue;
    }
    throw IoError(errnoText("write failed on", path_));
  }
}

std::size_t SerialPort::read(char* dst, std::size_t max, double timeout_s)
{
  pollfd p{fd_, POLLIN, 0};
  const int timeout_ms = timeout_s <= 0.0 ? 0 : static_cast<int>(timeout_s * 1000.0 + 0.5);
  int r;
  do
    r = ::poll(&p, 1, timeout_ms);
  while (r < 0 && errno == EINTR);
  if (r < 0)
    throw IoError(errnoText("poll failed on", path_));
  if (r == 0)
    return 0;
  if (p.revents & POLLIN)
  {
    const ssize_t n = ::read(fd_, dst, max);
    if (n > 0)
      return static_cast<std::size_t>(n);
    if (n < 0 && (errno == EAGAIN || errno == EINTR))
      return 0;
    throw IoError(n == 0 ? "device '" + path_ + "' hung up (unplugged?)" : errnoText("read failed on", path_));
  }
  throw IoError("device '" + path_ + "' hung up (unplugged?)");
}

void SerialPort::flush() { tcflush(fd_, TCIOFLUSH); }

PtyMaster::PtyMaster(const std::string& link_path) : link_path_(link_path)
{
  int slave = -1;
  char name[256] = {0};
  if (::openpty(&fd_, &slave, name, nullptr, nullptr) != 0)
    throw IoError(errnoText("openpty failed for", link_path));
  slave_path_ = name;
  makeRaw(slave, B0, slave_path_);
  ::close(slave);
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
  ::fcntl(fd_, F_SETFD, FD_CLOEXEC);
  // Without an open slave the master reads EIO; hold one so a host may come and go.
  slave_keepalive_fd_ = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  ::unlink(link_path.c_str());
  if (::symlink(slave_path_.c_str(), link_path.c_str()) != 0)
  {
    const std::string msg = errnoText("cannot create symlink", link_path);
    ::close(fd_);
    if (slave_keepalive_fd_ >= 0)
      ::close(slave_keepalive_fd_);
    throw IoError(msg);
  }
}

PtyMaster::~PtyMaster()
{
  ::unlink(link_path_.c_str());
  if (slave_keepalive_fd_ >= 0)
    ::close(slave_keepalive_fd_);
  if (fd_ >= 0)
    ::close(fd_);
}

void PtyMaster::writeAll(std::string_view bytes)
{
  std::size_t done = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (done < bytes.size())
  {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0)
    {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR))
    {
      // A host that stopped reading must not stall the emulator for ever: drop after 2 s.
      if (std::chrono::steady_clock::now() > deadline)
        return;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    throw IoError(errnoText("write failed on pty", link_path_));
  }
}

std::size_t PtyMaster::readSome(char* dst, std::size_t max)
{
  const ssize_t n = ::read(fd_, dst, max);
  if (n > 0)
    return static_cast<std::size_t>(n);
  return 0;
}
}  // namespace rover_turn_assist::common
