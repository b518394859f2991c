#pragma once
/// @file A URG-04LX / URG-04LX-UG01 speaking SCIP 2.0 over a common::ByteStream: the robust open
/// sequence of shared/reference/scip2-urg04lx.md §11.2, clock sync and MD/GD scans. ROS-free.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "rover_turn_assist/common/byte_stream.h"
#include "rover_turn_assist/scip/clock_offset.h"
#include "rover_turn_assist/scip/line_framer.h"
#include "rover_turn_assist/scip/types.h"

namespace rover_turn_assist::scip
{
/// Host clock in seconds (any epoch; the node passes ROS time). Used for deadlines and TM1.
using HostClock = std::function<double()>;

struct DeviceConfig
{
  double reply_timeout_s = 1.0;           ///< wait for one command reply
  double drain_quiet_s = 0.15;            ///< silence that ends a drain (§11.2 step 2)
  double drain_max_s = 1.5;               ///< a drain gives up after this (sensor still streaming)
  int handshake_attempts = 4;             ///< QT classification rounds before the open fails
  int clock_sync_rounds = 10;             ///< TM1 exchanges per clock sync
  std::size_t max_line_bytes = 512;       ///< longer lines are garbage
  std::size_t max_skipped_lines = 20000;  ///< unrelated lines tolerated while waiting for a reply
  bool lenient_parameter_sums = true;     ///< accept PP/II sums that include the ';' (§3.1)
};

/// What happened since the device was opened (for diagnostics).
struct DeviceCounters
{
  std::size_t skipped_lines = 0;  ///< lines that belonged to no awaited reply (stale data, garbage)
  std::size_t truncated_replies = 0;
  std::size_t checksum_errors = 0;  ///< scans dropped for a bad sum
};

/// One parsed reply: status ("00", "99", or the one-character SCIP 1.1 "0"/"E") and payload lines
/// (with their sum characters) up to, not including, the empty line.
struct Reply
{
  std::string echo;
  std::string status;
  std::vector<std::string> lines;
};

class Device
{
public:
  /// Open the sensor: drain, QT and classify the answer (SCIP 1.1 -> SCIP2.0; TM mode -> TM2;
  /// still streaming -> drain and QT again), RS, PP, VV once (a bad SERI sum is tolerated), II.
  /// Never sends intensity or multi-echo commands. stream and clock must outlive the Device.
  /// @throw TimeoutError if the sensor does not answer, ProtocolError/ChecksumError if PP is
  ///        missing keys, implausible or corrupt, IoError from the stream.
  Device(common::ByteStream& stream, const DeviceConfig& config, HostClock clock);

  const SensorParameters& parameters() const { return parameters_; }
  const VersionInfo& version() const { return version_; }
  const StatusInfo& status() const { return status_; }
  /// @return true if the sensor answered QT in SCIP 1.1 and was switched to SCIP 2.0.
  bool bootedInScip11() const { return booted_scip11_; }
  /// @return true if the sensor was in TM adjust mode and was released with TM2.
  bool recoveredFromTmMode() const { return recovered_tm_; }
  /// @return true if the sensor was still streaming when it was opened.
  bool wasStreaming() const { return was_streaming_; }
  const DeviceCounters& counters() const { return counters_; }

  /// TM0, clock_sync_rounds x TM1, TM2; the estimator is reset first and synchronised after.
  /// Must not be called while streaming. @throw DeviceError subclasses as above.
  void synchronizeClock(ClockOffsetEstimator& estimator);

  /// Send MD/MS and wait for its 00 acknowledgement.
  /// @throw ConfigError if the request lies outside PP's AMIN..AMAX or a field is out of range;
  ///        ProtocolError with the status if the sensor refuses it.
  void startStreaming(const ScanRequest& request);
  /// The next streamed scan. A scan with any bad sum is consumed to its end and reported as
  /// ChecksumError (never partly returned). @throw TimeoutError, ChecksumError, ProtocolError
  /// (truncated reply, unexpected status), IoError.
  RawScan readScan(double timeout_s);
  /// QT: stop streaming and switch the laser off (late scan lines are skipped). @throw as above.
  void stopStreaming();
  /// BM then GD/GS: one scan. @throw as readScan(), ConfigError as startStreaming().
  RawScan grabScan(const ScanRequest& request);

  /// Send one command line (without terminator) and return its reply, skipping unrelated lines.
  /// @throw TimeoutError, ChecksumError (bad status sum), IoError.
  Reply command(const std::string& line, double timeout_s);

private:
  bool readLine(std::string& line, double deadline_s);
  Reply awaitReply(const std::string& echo, double deadline_s, std::size_t* skipped);
  bool drain();  // @return true if the line went quiet, false if drain_max_s ran out
  void handshake();
  void validate(const ScanRequest& request) const;
  RawScan readScanReply(const std::string& echo_prefix, const char* status, const ScanRequest& request,
                        double deadline_s);
  static std::string requestLine(const ScanRequest& request, bool streaming);

  common::ByteStream& stream_;
  DeviceConfig config_;
  HostClock clock_;
  LineFramer framer_;
  std::vector<char> read_buffer_;
  std::string data_;  // concatenated data characters of the scan being read (reused)
  SensorParameters parameters_;
  VersionInfo version_;
  StatusInfo status_;
  ScanRequest stream_request_;
  std::string stream_prefix_;
  bool streaming_ = false;
  bool booted_scip11_ = false;
  bool recovered_tm_ = false;
  bool was_streaming_ = false;
  DeviceCounters counters_;
};

/// Parse a PP reply's payload lines. @throw ProtocolError naming a missing or non-numeric key,
/// ChecksumError for a bad sum (with lenient, a sum including the ';' is accepted).
SensorParameters parseParameters(const std::vector<std::string>& lines, bool lenient);
/// Parse a VV reply; bad sums and stray lines are tolerated (firmware quirk, §13).
VersionInfo parseVersion(const std::vector<std::string>& lines);
/// Parse an II reply; lines with bad sums are skipped.
StatusInfo parseStatus(const std::vector<std::string>& lines, bool lenient);
}  // namespace rover_turn_assist::scip
