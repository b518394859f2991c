#pragma once
/// @file termios serial port and pseudo-terminal helpers (POSIX).
#include <string>

#include "rover_turn_assist/common/byte_stream.h"

namespace rover_turn_assist::common
{
/// A raw 8N1 serial port (also a pty slave) opened O_RDWR|O_NOCTTY with an exclusive lock.
class SerialPort : public ByteStream
{
public:
  /// Open and configure the port. baud_bps is applied with cfsetspeed (no effect on USB CDC-ACM).
  /// @throw IoError naming the path and the errno text (a locked port suggests lsof).
  SerialPort(const std::string& path, int baud_bps);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void write(std::string_view bytes) override;
  std::size_t read(char* dst, std::size_t max, double timeout_s) override;
  void flush() override;
  std::string name() const override { return path_; }

  /// @return true if baud_bps is a rate termios can set.
  static bool isSupportedBaud(int baud_bps);

private:
  std::string path_;
  int fd_ = -1;
};

/// The master side of a pseudo-terminal, exposed at a symlink path (the emulator's end).
class PtyMaster
{
public:
  /// Create a pty in raw mode and point link_path at its slave. @throw IoError.
  explicit PtyMaster(const std::string& link_path);
  ~PtyMaster();  ///< closes the master (a host reading the slave sees a hang-up) and removes the link
  PtyMaster(const PtyMaster&) = delete;
  PtyMaster& operator=(const PtyMaster&) = delete;

  int fd() const { return fd_; }
  const std::string& slavePath() const { return slave_path_; }
  const std::string& linkPath() const { return link_path_; }
  /// Write everything, waiting while the pty buffer is full. @throw IoError.
  void writeAll(std::string_view bytes);
  /// Non-blocking read of what the host sent. @return bytes read (0 if none).
  std::size_t readSome(char* dst, std::size_t max);

private:
  int fd_ = -1;
  int slave_keepalive_fd_ = -1;  // keeps the pty open (no EIO) while no host has the slave open
  std::string slave_path_;
  std::string link_path_;
};
}  // namespace rover_turn_assist::common
