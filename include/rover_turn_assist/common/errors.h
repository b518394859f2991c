#pragma once
/// @file Exception hierarchy shared by every ROS-free core library.
#include <stdexcept>
#include <string>

namespace rover_turn_assist
{
/// A configuration value, parameter or configuration file is invalid. The message names the key.
class ConfigError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Input data (a file, a message, a map) is malformed or inconsistent. The message names the item.
class DataError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// A device (serial port, sensor, microcontroller) failed. Subclasses say how.
class DeviceError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The operating system refused an I/O operation; the message carries the path and errno text.
class IoError : public DeviceError
{
public:
  using DeviceError::DeviceError;
};

/// The device did not answer in time.
class TimeoutError : public DeviceError
{
public:
  using DeviceError::DeviceError;
};

/// A received line or frame failed its checksum or CRC.
class ChecksumError : public DeviceError
{
public:
  using DeviceError::DeviceError;
};

/// The device answered something the protocol does not allow at this point.
class ProtocolError : public DeviceError
{
public:
  using DeviceError::DeviceError;
};
}  // namespace rover_turn_assist
