#include "rover_turn_assist/scip/device.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/scip/codec.h"

namespace rover_turn_assist::scip
{
namespace
{
// Splits "KEY:value;S" (or a quirky "KEY:value" without sum) into key and value.
bool splitParameter(const std::string& line, std::string& key, std::string& value)
{
  const std::size_t colon = line.find(':');
  if (colon == std::string::npos || colon == 0)
    return false;
  key = line.substr(0, colon);
  std::size_t end = line.size();
  if (end >= 2 && line[end - 2] == ';')
    end -= 2;
  value = line.substr(colon + 1, end - colon - 1);
  return true;
}

bool parseInt(const std::string& s, int& out)
{
  if (s.empty() || s.size() > 9)
    return false;
  int v = 0;
  for (const char c : s)
  {
    if (c < '0' || c > '9')
      return false;
    v = v * 10 + (c - '0');
  }
  out = v;
  return true;
}

// Status line "XYs": two status characters and a sum; "0"/"E": SCIP 1.1's one-character status.
std::string parseStatusLine(const std::string& line, const std::string& device)
{
  if (line.size() == 1)
    return line;
  if (line.size() != 3)
    throw ProtocolError("malformed status line '" + line + "' from " + device);
  if (!hasValidChecksum(line))
    throw ChecksumError("bad sum on status line '" + line + "' from " + device);
  return line.substr(0, 2);
}

bool isHardwareStatus(const std::string& st)
{
  int v = 0;
  return parseInt(st, v) && v >= 50 && v <= 97;
}
}  // namespace

SensorParameters parseParameters(const std::vector<std::string>& lines, bool lenient)
{
  SensorParameters pp;
  const char* keys[] = {"DMIN", "DMAX", "ARES", "AMIN", "AMAX", "AFRT", "SCAN"};
  int* fields[] = {&pp.dmin_mm, &pp.dmax_mm, &pp.ares, &pp.amin, &pp.amax, &pp.afrt, &pp.scan_rpm};
  bool seen[7] = {false, false, false, false, false, false, false};
  bool model_seen = false;
  for (const std::string& line : lines)
  {
    if (!hasValidParameterChecksum(line, lenient))
      throw ChecksumError("bad sum on PP line '" + line + "'");
    std::string key, value;
    if (!splitParameter(line, key, value))
      throw ProtocolError("malformed PP line '" + line + "'");
    if (key == "MODL")
    {
      pp.model = value;
      model_seen = true;
      continue;
    }
    for (int i = 0; i < 7; ++i)
    {
      if (key != keys[i])
        continue;
      if (!parseInt(value, *fields[i]))
        throw ProtocolError("PP " + key + " is not a number: '" + value + "'");
      seen[i] = true;
    }
  }
  if (!model_seen)
    throw ProtocolError("PP reply without MODL");
  for (int i = 0; i < 7; ++i)
    if (!seen[i])
      throw ProtocolError(std::string("PP reply without ") + keys[i]);
  if (!pp.plausible())
    throw ProtocolError("implausible PP geometry (DMIN " + std::to_string(pp.dmin_mm) + ", DMAX " +
                        std::to_string(pp.dmax_mm) + ", ARES " + std::to_string(pp.ares) + ", AMIN " +
                        std::to_string(pp.amin) + ", AMAX " + std::to_string(pp.amax) + ", AFRT " +
                        std::to_string(pp.afrt) + ", SCAN " + std::to_string(pp.scan_rpm) + ")");
  return pp;
}

VersionInfo parseVersion(const std::vector<std::string>& lines)
{
  VersionInfo vv;
  for (const std::string& line : lines)
  {
    std::string key, value;
    if (!splitParameter(line, key, value))
      continue;  // the quirky firmware's extra line break leaves a fragment
    const bool sum_ok = hasValidParameterChecksum(line, false);
    if (key == "VEND")
      vv.vendor = value;
    else if (key == "PROD")
      vv.product = value;
    else if (key == "FIRM")
      vv.firmware = value;
    else if (key == "PROT")
      vv.protocol = value;
    else if (key == "SERI")
    {
      vv.serial = value;
      vv.serial_checksum_ok = sum_ok;
    }
  }
  return vv;
}

StatusInfo parseStatus(const std::vector<std::string>& lines, bool lenient)
{
  StatusInfo ii;
  for (const std::string& line : lines)
  {
    std::string key, value;
    if (hasValidParameterChecksum(line, lenient) && splitParameter(line, key, value))
      ii.fields[key] = value;
  }
  return ii;
}

Device::Device(common::ByteStream& stream, const DeviceConfig& config, HostClock clock)
  : stream_(stream),
    config_(config),
    clock_(std::move(clock)),
    framer_(config.max_line_bytes),
    read_buffer_(4096)
{
  handshake();
}

bool Device::readLine(std::string& line, double deadline_s)
{
  while (!framer_.pop(line))
  {
    const double remaining = deadline_s - clock_();
    if (remaining <= 0.0)
      return false;
    const std::size_t n = stream_.read(read_buffer_.data(), read_buffer_.size(), remaining);
    framer_.feed(std::string_view(read_buffer_.data(), n));
  }
  return true;
}

bool Device::drain()
{
  const double start = clock_();
  double last_data = start;
  for (;;)
  {
    const double now = clock_();
    if (now - last_data >= config_.drain_quiet_s)
    {
      framer_.clear();
      return true;
    }
    if (now - start >= config_.drain_max_s)
      break;
    const std::size_t n = stream_.read(read_buffer_.data(), read_buffer_.size(), config_.drain_quiet_s);
    if (n > 0)
      last_data = clock_();
  }
  framer_.clear();
  return false;
}

Reply Device::awaitReply(const std::string& echo, double deadline_s, std::size_t* skipped)
{
  Reply reply;
  std::string line;
  std::size_t skipped_here = 0;
  for (;;)
  {
    if (!readLine(line, deadline_s))
      throw TimeoutError("no reply to '" + echo + "' from " + stream_.name());
    // Garbage without a line break may precede the echo on the same line.
    const std::size_t pos = line.find(echo);
    if (pos != std::string::npos && line.size() - pos == echo.size())
      break;
    ++skipped_here;
    ++counters_.skipped_lines;
    if (skipped_here > config_.max_skipped_lines)
      throw ProtocolError("no echo of '" + echo + "' within " + std::to_string(skipped_here) + " lines from " +
                          stream_.name());
  }
  if (skipped)
    *skipped = skipped_here;
  reply.echo = echo;
  if (!readLine(line, deadline_s))
    throw TimeoutError("reply to '" + echo + "' from " + stream_.name() + " ended after the echo");
  reply.status = parseStatusLine(line, stream_.name());
  for (;;)
  {
    if (!readLine(line, deadline_s))
      throw TimeoutError("reply to '" + echo + "' from " + stream_.name() + " has no end");
    if (line.empty())
      break;
    if (reply.lines.size() > 64)
      throw ProtocolError("reply to '" + echo + "' from " + stream_.name() + " is too long");
    reply.lines.push_back(line);
  }
  return reply;
}

Reply Device::command(const std::string& line, double timeout_s)
{
  stream_.write(line + "\n");
  return awaitReply(line, clock_() + timeout_s, nullptr);
}

void Device::handshake()
{
  stream_.flush();
  framer_.clear();
  stream_.write("\n");
  // Data that never pauses for drain_quiet_s is a sensor still streaming from a previous host.
  was_streaming_ = !drain();
  bool ok = false;
  std::string last_problem = "no answer";
  for (int attempt = 0; attempt < config_.handshake_attempts && !ok; ++attempt)
  {
    Reply r;
    std::size_t skipped = 0;
    try
    {
      stream_.write("QT\n");
      r = awaitReply("QT", clock_() + config_.reply_timeout_s, &skipped);
    }
    catch (const TimeoutError&)
    {
      // A sensor streaming at full speed may bury the echo: drain and ask again.
      drain();
      continue;
    }
    catch (const ProtocolError& e)
    {
      last_problem = e.what();
      drain();
      continue;
    }
    catch (const ChecksumError& e)
    {
      last_problem = e.what();
      drain();
      continue;
    }
    if (r.status == "E")
    {
      booted_scip11_ = true;
      try
      {
        command("SCIP2.0", config_.reply_timeout_s);
      }
      catch (const DeviceError& e)
      {
        if (dynamic_cast<const IoError*>(&e))
          throw;
        last_problem = e.what();
      }
      drain();
    }
    else if (r.status == "0E")
    {
      recovered_tm_ = true;
      try
      {
        command("TM2", config_.reply_timeout_s);
      }
      catch (const DeviceError& e)
      {
        if (dynamic_cast<const IoError*>(&e))
          throw;
        last_problem = e.what();
      }
    }
    else if (r.status == "00")
    {
      if (skipped > 0)
      {
        // Scan lines before the echo: it was streaming. Make sure nothing is in flight.
        was_streaming_ = true;
        drain();
      }
      else
        ok = true;
    }
    else
    {
      last_problem = "QT answered with status " + r.status;
      drain();
    }
  }
  if (!ok)
    throw TimeoutError("no SCIP 2.0 answer to QT from " + stream_.name() + " (" + last_problem + ")");

  Reply rs = command("RS", config_.reply_timeout_s);
  if (rs.status != "00")
    throw ProtocolError("RS refused with status " + rs.status + " by " + stream_.name());
  Reply pp = command("PP", config_.reply_timeout_s);
  if (pp.status != "00")
    throw ProtocolError("PP refused with status " + pp.status + " by " + stream_.name());
  parameters_ = parseParameters(pp.lines, config_.lenient_parameter_sums);
  Reply vv = command("VV", config_.reply_timeout_s);
  if (vv.status != "00")
    throw ProtocolError("VV refused with status " + vv.status + " by " + stream_.name());
  version_ = parseVersion(vv.lines);
  Reply ii = command("II", config_.reply_timeout_s);
  if (ii.status != "00")
    throw ProtocolError("II refused with status " + ii.status + " by " + stream_.name());
  status_ = parseStatus(ii.lines, config_.lenient_parameter_sums);
}

void Device::synchronizeClock(ClockOffsetEstimator& estimator)
{
  estimator.reset();
  Reply tm0 = command("TM0", config_.reply_timeout_s);
  if (tm0.status != "00" && tm0.status != "02")
    throw ProtocolError("TM0 refused with status " + tm0.status + " by " + stream_.name());
  const int rounds = config_.clock_sync_rounds < 1 ? 1 : config_.clock_sync_rounds;
  for (int i = 0; i < rounds; ++i)
  {
    const double sent = clock_();
    stream_.write("TM1\n");
    Reply r = awaitReply("TM1", sent + config_.reply_timeout_s, nullptr);
    const double received = clock_();
    if (r.status != "00" || r.lines.size() != 1 || r.lines[0].size() != 5)
      throw ProtocolError("malformed TM1 reply (status " + r.status + ") from " + stream_.name());
    if (!hasValidChecksum(r.lines[0]))
      throw ChecksumError("bad sum on TM1 time '" + r.lines[0] + "' from " + stream_.name());
    if (!std::all_of(r.lines[0].begin(), r.lines[0].end() - 1, isDataChar))
      throw ProtocolError("invalid characters in the TM1 time from " + stream_.name());
    estimator.addSyncSample(decodeValue(std::string_view(r.lines[0]).substr(0, 4)), sent, received);
  }
  Reply tm2 = command("TM2", config_.reply_timeout_s);
  if (tm2.status != "00")
    throw ProtocolError("TM2 refused with status " + tm2.status + " by " + stream_.name());
  estimator.finishSync();
}

void Device::validate(const ScanRequest& r) const
{
  if (r.start_step < parameters_.amin || r.end_step > parameters_.amax || r.start_step > r.end_step)
    throw ConfigError("scan steps " + std::to_string(r.start_step) + ".." + std::to_string(r.end_step) +
                      " outside the sensor's " + std::to_string(parameters_.amin) + ".." +
                      std::to_string(parameters_.amax));
  if (r.cluster < 1 || r.cluster > 99)
    throw ConfigError("cluster " + std::to_string(r.cluster) + " outside 1..99");
  if (r.interval < 0 || r.interval > 9)
    throw ConfigError("scan interval " + std::to_string(r.interval) + " outside 0..9");
  if (r.scans < 0 || r.scans > 99)
    throw ConfigError("scan count " + std::to_string(r.scans) + " outside 0..99");
}

std::string Device::requestLine(const ScanRequest& r, bool streaming)
{
  char buf[32];
  if (streaming)
    std::snprintf(buf, sizeof buf, "%s%02d", r.streamPrefix().c_str(), r.scans);
  else
    std::snprintf(buf, sizeof buf, "G%c%04d%04d%02d", r.two_char ? 'S' : 'D', r.start_step, r.end_step, r.cluster);
  return buf;
}

void Device::startStreaming(const ScanRequest& request)
{
  validate(request);
  const std::string line = requestLine(request, true);
  Reply ack = command(line, config_.reply_timeout_s);
  if (ack.status != "00")
    throw ProtocolError(line + " refused with status " + ack.status + " by " + stream_.name());
  stream_request_ = request;
  stream_prefix_ = request.streamPrefix();
  streaming_ = true;
}

RawScan Device::readScan(double timeout_s)
{
  if (!streaming_)
    throw ProtocolError("readScan() without startStreaming() on " + stream_.name());
  return readScanReply(stream_prefix_, "99", stream_request_, clock_() + timeout_s);
}

void Device::stopStreaming()
{
  streaming_ = false;
  Reply r = command("QT", config_.reply_timeout_s);
  if (r.status != "00")
    throw ProtocolError("QT refused with status " + r.status + " by " + stream_.name());
}

RawScan Device::grabScan(const ScanRequest& request)
{
  validate(request);
  Reply bm = command("BM", config_.reply_timeout_s);
  if (bm.status != "00" && bm.status != "02")
    throw ProtocolError("BM refused with status " + bm.status + " by " + stream_.name() +
                        (bm.status == "01" ? " (laser malfunction)" : ""));
  const std::string line = requestLine(request, false);
  stream_.write(line + "\n");
  return readScanReply(line, "00", request, clock_() + config_.reply_timeout_s);
}

RawScan Device::readScanReply(const std::string& echo_prefix, const char* ok_status, const ScanRequest& request,
                              double deadline_s)
{
  // MD/MS echoes end in the two-digit countdown; GD/GS echoes are the request itself.
  const std::size_t echo_size = echo_prefix.size() + (echo_prefix[0] == 'M' ? 2 : 0);
  std::string line;
  RawScan scan;
  for (;;)
  {
    std::size_t skipped = 0;
    for (;;)
    {
      if (!readLine(line, deadline_s))
        throw TimeoutError("no scan from " + stream_.name());
      const std::size_t pos = line.find(echo_prefix);
      if (pos != std::string::npos && line.size() - pos == echo_size)
      {
        if (pos > 0)
          line.erase(0, pos);
        break;
      }
      ++counters_.skipped_lines;
      if (++skipped > config_.max_skipped_lines)
        throw ProtocolError("no scan echo within " + std::to_string(skipped) + " lines from " + stream_.name());
    }
    if (echo_size > echo_prefix.size())
    {
      const std::string count = line.substr(echo_prefix.size());
      if (!parseInt(count, scan.remaining))
        throw ProtocolError("malformed scan echo '" + line + "' from " + stream_.name());
    }
    if (!readLine(line, deadline_s))
      throw TimeoutError("scan from " + stream_.name() + " ended after the echo");
    const std::string st = parseStatusLine(line, stream_.name());
    if (st == ok_status)
      break;
    // Anything else (a late MD acknowledgement, an error) is a whole reply: skip to its end.
    while (readLine(line, deadline_s) && !line.empty())
    {}
    if (st == "00" && ok_status[0] == '9')
      continue;
    if (isHardwareStatus(st))
      throw DeviceError("sensor " + stream_.name() + " reports hardware trouble, status " + st);
    throw ProtocolError("scan status " + st + " from " + stream_.name());
  }

  const int chars = request.two_char ? 2 : 3;
  const std::size_t expected_chars = static_cast<std::size_t>(request.valueCount()) * chars;
  data_.clear();
  bool have_timestamp = false;
  bool bad_sum = false;
  std::size_t lines = 0;
  const std::size_t max_lines = expected_chars / BLOCK_CHARS + 3;
  for (;;)
  {
    if (!readLine(line, deadline_s))
      throw TimeoutError("scan from " + stream_.name() + " has no end");
    if (line.empty())
      break;
    // The next reply's echo inside a scan means this one was cut short.
    const std::size_t echo_pos = line.find(echo_prefix);
    if (echo_pos != std::string::npos && line.size() - echo_pos == echo_size)
    {
      framer_.pushFront(line.substr(echo_pos));
      ++counters_.truncated_replies;
      throw ProtocolError("truncated scan from " + stream_.name());
    }
    if (++lines > max_lines)
    {
      ++counters_.truncated_replies;
      throw ProtocolError("scan from " + stream_.name() + " has too many lines");
    }
    const bool sum_ok = hasValidChecksum(line);
    bad_sum = bad_sum || !sum_ok;
    if (!have_timestamp)
    {
      // The first line is the timestamp even when corrupt, so data lines keep their place.
      have_timestamp = true;
      if (!sum_ok)
        continue;
      if (line.size() != 5)
        throw ProtocolError("malformed scan timestamp line from " + stream_.name());
      if (!std::all_of(line.begin(), line.end() - 1, isDataChar))
        throw ProtocolError("invalid characters in the scan timestamp from " + stream_.name());
      scan.timestamp_ms = decodeValue(std::string_view(line).substr(0, 4));
      continue;
    }
    if (sum_ok)
      data_.append(line, 0, line.size() - 1);
  }
  scan.host_receipt_s = clock_();
  if (bad_sum)
  {
    ++counters_.checksum_errors;
    throw ChecksumError("scan with a bad line sum from " + stream_.name() + " dropped");
  }
  if (!have_timestamp || data_.size() != expected_chars)
  {
    ++counters_.truncated_replies;
    throw ProtocolError("scan from " + stream_.name() + " has " + std::to_string(data_.size()) + " data characters, " +
                        std::to_string(expected_chars) + " expected");
  }
  try
  {
    decodeValues(data_, chars, scan.values);
  }
  catch (const DataError& e)
  {
    // A line whose sum matched by chance but which holds non-data bytes (garbage).
    throw ProtocolError(std::string(e.what()) + " in a scan from " + stream_.name());
  }
  scan.start_step = request.start_step;
  scan.cluster = request.cluster < 1 ? 1 : request.cluster;
  return scan;
}
}  // namespace rover_turn_assist::scip
