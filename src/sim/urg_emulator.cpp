#include "rover_turn_assist/sim/urg_emulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <random>

#include "rover_turn_assist/scip/codec.h"

namespace rover_turn_assist::sim
{
namespace
{
using scip::appendDataBlocks;
using scip::appendEncoded;
using scip::appendLineWithChecksum;
using scip::checksum;

constexpr int LAST_STEP = 768;  // step 768 = +135 deg, the last commandable step [SPEC p5]
constexpr int RAW_STEPS = LAST_STEP + 1;
constexpr int DEFAULT_RPM = 600;
constexpr int DMIN_MM = 20;
constexpr std::size_t MAX_TAG = 16;
constexpr std::size_t MAX_INPUT_LINE = 256;  // a longer unterminated line is dropped
constexpr double CATCH_UP_S = 1.0;           // a host that pumps rarely gets at most this many scans

struct ProfileStrings
{
  const char* product;
  const char* firmware;
  const char* serial;
  const char* model;
};

// §8.1 (classic, every sum verified) and §8.2 (UG01).
const ProfileStrings CLASSIC{"SOKUIKI Sensor URG-04LX", "3.1.00(18/Jan./2007)", "H0614967",
                             "URG-04LX(Hokuyo Automatic Co.,Ltd.)"};
const ProfileStrings UG01{"SOKUIKI Sensor URG-04LX-UG01(Simple-URG)", "3.4.03(17/Dec./2012)", "H1620274",
                          "URG-04LX-UG01(Simple-URG)(Hokuyo Automatic Co.,Ltd.)"};

bool allDigits(std::string_view s)
{
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

int toInt(std::string_view s)
{
  int v = 0;
  for (const char c : s)
    v = v * 10 + (c - '0');
  return v;
}

bool validTagChar(char c)
{
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == ' ' || c == '.' ||
         c == '_' || c == '+' || c == '@';
}

std::string statusReply(const std::string& echo, const char* st)
{
  std::string out = echo + "\n";
  appendLineWithChecksum(out, st);
  out.push_back('\n');
  return out;
}

void appendParameter(std::string& out, const std::string& key_value)
{
  // §3.1: the sum covers KEY:value, not the ';'.
  out += key_value;
  out.push_back(';');
  out.push_back(checksum(key_value));
  out.push_back('\n');
}
}  // namespace

struct UrgEmulator::Impl
{
  enum class Mode
  {
    Scip11,
    Scip20,
    TmAdjust
  };

  struct Stream
  {
    bool active = false;
    bool two_char = false;
    int start = 44, end = 725, cluster = 1, interval = 0, scans = 0;
    int sent = 0;
    int skip_counter = 0;
    std::string prefix;  // echo without the countdown
    std::string tag;     // ";tag" or empty
    double since_s = 0;  // only scans whose step 0 passes after the command are sent
  };

  struct Gd
  {
    std::string echo;
    bool two_char = false;
    int start = 0, end = 0, cluster = 1;
  };

  UrgProfile profile;
  UrgFaults faults;
  UrgScanSource source;
  UrgScanObserver observer;
  UrgFaultCounters counters;
  std::mt19937 rng;
  const ProfileStrings& strings;

  Mode mode = Mode::Scip20;
  bool laser_on = false;
  double laser_on_s = 0;
  double clock_base_s = 0;
  double clock_base_ms = 0;
  int speed_level = 0;
  int rpm = DEFAULT_RPM;
  int baud = 19200;
  bool high_sensitivity = false;
  double next_step0_s = 0;
  bool have_latest = false;
  UrgRawScan latest;
  UrgRawScan scratch;
  std::uint32_t latest_ts = 0;
  double latest_step0_s = 0;
  Stream stream;
  bool gd_pending = false;
  Gd gd;
  std::deque<std::string> queued;  // commands waiting behind a GD that waits for its scan
  std::string input;
  bool last_cr = false;

  Impl(UrgProfile p, const UrgFaults& f, UrgScanSource src, double now_s)
    : profile(p),
      faults(f),
      source(std::move(src)),
      rng(f.seed),
      strings(p == UrgProfile::Classic ? CLASSIC : UG01)
  {
    boot(now_s);
  }

  double period() const { return 60.0 / rpm; }
  // Data leave the sensor once step 768 has been swept.
  double sweepTime() const { return period() * RAW_STEPS / 1024.0; }

  void boot(double now_s)
  {
    mode = profile == UrgProfile::Classic ? Mode::Scip11 : Mode::Scip20;
    laser_on = false;
    clock_base_s = now_s;
    clock_base_ms = faults.initial_clock_ms;
    speed_level = 0;
    rpm = DEFAULT_RPM;
    baud = 19200;
    high_sensitivity = false;
    next_step0_s = now_s;
    have_latest = false;
    stream = Stream();
    gd_pending = false;
    queued.clear();
    input.clear();
    last_cr = false;
    // The stuck states are SCIP 2.0 states, so they override the classic SCIP 1.1 boot.
    if (faults.stuck_tm_mode)
      mode = Mode::TmAdjust;
    else if (faults.stuck_streaming)
    {
      mode = Mode::Scip20;
      laser_on = true;
      laser_on_s = now_s;
      stream.active = true;
      stream.prefix = "MD0044072501";
      stream.prefix += '0';
      stream.since_s = now_s;
    }
  }

  std::uint32_t clockMs(double t) const
  {
    const double ms = clock_base_ms + (t - clock_base_s) * 1000.0 * (1.0 + faults.clock_drift_ppm * 1e-6);
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::floor(std::max(ms, 0.0))) & scip::TIMESTAMP_MASK);
  }

  bool chance(double rate) { return rate > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < rate; }

  void maybeGarbage(std::string& out)
  {
    if (!chance(faults.garbage_rate))
      return;
    const int n = std::uniform_int_distribution<int>(1, 32)(rng);
    for (int i = 0; i < n; ++i)
      out.push_back(static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng)));
    ++counters.garbage_insertions;
  }

  // A data line with its sum, possibly corrupted by fault injection.
  void appendDataLine(std::string& out, std::string_view line, bool& corrupted)
  {
    char sum = checksum(line);
    if (chance(faults.checksum_corruption_rate))
    {
      // Any other character of the sum range 0x30..0x6F.
      sum = static_cast<char>(0x30 + (sum - 0x30 + std::uniform_int_distribution<int>(1, 63)(rng)) % 64);
      ++counters.corrupted_lines;
      corrupted = true;
    }
    out.append(line);
    out.push_back(sum);
    out.push_back('\n');
  }

  std::string scanMessage(const std::string& echo, const char* st, std::uint32_t ts, const UrgRawScan& raw, int start,
                          int end, int cluster, bool two_char)
  {
    std::string out = echo + "\n";
    appendLineWithChecksum(out, st);
    bool corrupted = false;
    std::string ts_chars;
    appendEncoded(ts_chars, ts, 4);
    appendDataLine(out, ts_chars, corrupted);
    const int c = std::max(cluster, 1);
    const int chars = two_char ? 2 : 3;
    const std::uint32_t cap = two_char ? 4095u : 262143u;
    std::string data;
    data.reserve(static_cast<std::size_t>((end - start) / c + 1) * chars);
    for (int first = start; first <= end; first += c)
    {
      const int last = std::min(end, first + c - 1);
      // §5.3: a cluster reports the minimum non-error value; an all-error group its first code.
      std::uint32_t v = raw[first];
      bool have_valid = false;
      for (int s = first; s <= last; ++s)
      {
        if (raw[s] >= static_cast<std::uint32_t>(DMIN_MM) && (!have_valid || raw[s] < v))
        {
          v = raw[s];
          have_valid = true;
        }
      }
      appendEncoded(data, std::min(v, cap), chars);
    }
    for (std::size_t pos = 0; pos < data.size(); pos += scip::BLOCK_CHARS)
      appendDataLine(out, std::string_view(data).substr(pos, scip::BLOCK_CHARS), corrupted);
    out.push_back('\n');
    ++counters.scans_sent;
    if (corrupted)
      ++counters.corrupted_scans;
    if (chance(faults.truncation_rate))
    {
      // Cut anywhere after the echo, always losing at least the final empty line.
      const std::size_t from = echo.size() + 1;
      out.resize(std::uniform_int_distribution<std::size_t>(from, out.size() - 1)(rng));
      ++counters.truncated_replies;
    }
    maybeGarbage(out);
    return out;
  }

  std::string gdReply()
  {
    gd_pending = false;
    return scanMessage(gd.echo, "00", latest_ts, latest, gd.start, gd.end, gd.cluster, gd.two_char);
  }

  void generateScan(double step0_s, std::string& out)
  {
    scratch.assign(RAW_STEPS, 0);
    if (source)
      source(step0_s, scratch);
    scratch.resize(RAW_STEPS, 0);
    const std::uint32_t ts = clockMs(step0_s);
    if (observer)
      observer(ts, scratch);
    latest.swap(scratch);
    latest_ts = ts;
    latest_step0_s = step0_s;
    have_latest = true;
    if (gd_pending)
    {
      out += gdReply();
      drainQueue(out);
    }
    if (stream.active && step0_s >= stream.since_s)
    {
      const bool send = stream.skip_counter == 0;
      stream.skip_counter = (stream.skip_counter + 1) % (stream.interval + 1);
      if (send)
      {
        const int remaining = stream.scans == 0 ? 0 : stream.scans - stream.sent - 1;
        char count[16];
        std::snprintf(count, sizeof count, "%02d", remaining);
        out += scanMessage(stream.prefix + count + stream.tag, "99", ts, latest, stream.start, stream.end,
                           stream.cluster, stream.two_char);
        ++stream.sent;
        if (stream.scans > 0 && stream.sent >= stream.scans)
        {
          stream.active = false;
          laser_on = false;  // MD switches the laser off again after N scans [SPEC p10]
        }
      }
    }
  }

  void advanceTo(double now_s, std::string& out)
  {
    if (now_s - (next_step0_s + sweepTime()) > CATCH_UP_S)
      next_step0_s += std::floor((now_s - CATCH_UP_S - next_step0_s) / period()) * period();
    while (next_step0_s + sweepTime() <= now_s)
    {
      const double step0 = next_step0_s;
      next_step0_s += period();
      if (laser_on && step0 >= laser_on_s)
        generateScan(step0, out);
    }
  }

  double last_now_s = 0;

  void drainQueue(std::string& out)
  {
    while (!gd_pending && !queued.empty())
    {
      const std::string line = queued.front();
      queued.pop_front();
      out += handle(line, last_now_s);
    }
  }

  std::string handle(const std::string& line, double now_s)
  {
    if (line.empty())
      return {};
    if (mode == Mode::Scip11)
    {
      if (line == "SCIP2.0")
      {
        mode = Mode::Scip20;
        return "SCIP2.0\n0\n\n";  // SCIP 1.1 status: one character, no sum [SPEC p3]
      }
      // SCIP 1.1 refuses a SCIP 2.0 command with a one-character 'E' (urg_c relies on it).
      return line + "\nE\n\n";
    }
    std::string reply = dispatch(line, now_s);
    maybeGarbage(reply);
    return reply;
  }

  std::string dispatch(const std::string& line, double now_s)
  {
    const std::size_t semi = line.find(';');
    const std::string body = line.substr(0, semi);
    std::string tag;
    if (semi != std::string::npos)
    {
      tag = line.substr(semi);
      if (tag.size() - 1 > MAX_TAG)
        return statusReply(line, "0G");
      if (!std::all_of(tag.begin() + 1, tag.end(), validTagChar))
        return statusReply(line, "0H");
    }
    if (body == "SCIP2.0")
      return statusReply(line, "0E");  // already SCIP 2.0 (UG01 behaviour, §1.2)
    const std::string cmd = body.substr(0, 2);
    if (mode == Mode::TmAdjust && cmd != "TM")
      return statusReply(line, "0E");  // adjust mode accepts nothing else (§15 #6, urg_c's reading)
    // Fixed parameter length per command (urg_stamped's reading of 0C/0D, §7).
    std::size_t fixed = 0;
    if (cmd == "VV" || cmd == "PP" || cmd == "II" || cmd == "BM" || cmd == "QT" || cmd == "RS")
      fixed = 2;
    else if (cmd == "TM" || cmd == "HS")
      fixed = 3;
    else if (cmd == "CR")
      fixed = 4;
    else if (cmd == "SS")
      fixed = 8;
    else if (cmd == "GD" || cmd == "GS")
      fixed = 12;
    else if (cmd == "MD" || cmd == "MS")
      fixed = 15;
    else
      return statusReply(line, "0E");  // includes ME/GE/HD/ND, which the URG-04LX does not have
    if (body.size() < fixed)
      return statusReply(line, "0C");
    if (body.size() > fixed)
      return statusReply(line, "0D");
    const std::string_view p = std::string_view(body).substr(2);

    if (cmd == "VV")
      return versionReply(line);
    if (cmd == "PP")
      return parameterReply(line);
    if (cmd == "II")
      return statusInfoReply(line, now_s);
    if (cmd == "BM")
    {
      if (laser_on)
        return statusReply(line, "02");
      laser_on = true;
      laser_on_s = now_s;
      return statusReply(line, "00");
    }
    if (cmd == "QT")
    {
      stopMeasuring();
      return statusReply(line, "00");
    }
    if (cmd == "RS")
    {
      stopMeasuring();
      speed_level = 0;
      setRpm(DEFAULT_RPM, now_s);
      baud = 19200;
      clock_base_s = now_s;
      clock_base_ms = 0;
      return statusReply(line, "00");
    }
    if (cmd == "TM")
      return timeReply(line, p[0], now_s);
    if (cmd == "SS")
    {
      if (!allDigits(p))
        return statusReply(line, "01");
      const int rate = toInt(p);
      const int rates[] = {19200, 57600, 115200, 250000, 500000, 750000};
      if (std::find(std::begin(rates), std::end(rates), rate) == std::end(rates))
        return statusReply(line, "02");
      if (rate == baud)
        return statusReply(line, "03");
      baud = rate;
      return statusReply(line, "00");
    }
    if (cmd == "CR")
    {
      if (!allDigits(p))
        return statusReply(line, "01");
      int level = toInt(p);
      if (level > 10 && level != 99)
        return statusReply(line, "02");
      if (level == 99)
        level = 0;
      if (level == speed_level)
        return statusReply(line, "03");
      speed_level = level;
      // Ten slower levels of 10 rpm each (the real step size is not documented).
      setRpm(DEFAULT_RPM - 10 * level, now_s);
      return statusReply(line, "00");
    }
    if (cmd == "HS")
    {
      if (p[0] != '0' && p[0] != '1')
        return statusReply(line, "01");
      if (profile == UrgProfile::Classic)
        return statusReply(line, "03");  // HS needs firmware >= 3.2.00 [SPEC p18]
      if ((p[0] == '1') == high_sensitivity)
        return statusReply(line, "02");
      high_sensitivity = p[0] == '1';
      return statusReply(line, "00");
    }
    // GD/GS/MD/MS: fields validated in order [SPEC p11, p13].
    const std::string_view start = p.substr(0, 4), end = p.substr(4, 4), cluster = p.substr(8, 2);
    if (!allDigits(start))
      return statusReply(line, "01");
    if (!allDigits(end))
      return statusReply(line, "02");
    if (!allDigits(cluster))
      return statusReply(line, "03");
    if (toInt(end) > LAST_STEP)
      return statusReply(line, "04");
    if (toInt(end) < toInt(start))
      return statusReply(line, "05");
    const bool two_char = cmd[1] == 'S';
    if (cmd[0] == 'G')
    {
      if (!laser_on)
        return statusReply(line, "10");
      gd.echo = line;
      gd.two_char = two_char;
      gd.start = toInt(start);
      gd.end = toInt(end);
      gd.cluster = toInt(cluster);
      if (have_latest && laserOnBeforeLatest())
        return gdReply();
      gd_pending = true;  // answered with the first scan swept after the laser came on
      return {};
    }
    const std::string_view interval = p.substr(10, 1), scans = p.substr(11, 2);
    if (!allDigits(interval))
      return statusReply(line, "06");
    if (!allDigits(scans))
      return statusReply(line, "07");
    stream = Stream();
    stream.active = true;
    stream.two_char = two_char;
    stream.start = toInt(start);
    stream.end = toInt(end);
    stream.cluster = toInt(cluster);
    stream.interval = toInt(interval);
    stream.scans = toInt(scans);
    stream.prefix = body.substr(0, 13);
    stream.tag = tag;
    stream.since_s = now_s;
    if (!laser_on)
    {
      laser_on = true;
      laser_on_s = now_s;
    }
    return statusReply(line, "00");
  }

  bool laserOnBeforeLatest() const { return latest_step0_s >= laser_on_s; }

  void stopMeasuring()
  {
    stream.active = false;
    laser_on = false;
    gd_pending = false;
  }

  void setRpm(int new_rpm, double now_s)
  {
    if (new_rpm == rpm)
      return;
    rpm = new_rpm;
    next_step0_s = std::max(next_step0_s, now_s);
  }

  std::string versionReply(const std::string& echo)
  {
    std::string out = echo + "\n00P\n";
    appendParameter(out, "VEND:Hokuyo Automatic Co.,Ltd.");
    appendParameter(out, std::string("PROD:") + strings.product);
    appendParameter(out, std::string("FIRM:") + strings.firmware);
    appendParameter(out, "PROT:SCIP 2.0");
    const std::string seri = std::string("SERI:") + strings.serial;
    if (faults.vv_quirk)
    {
      // Firmware quirk (urg_c PR #4): wrong SERI sum and an extra line break.
      out += seri + ";";
      out.push_back(static_cast<char>(0x30 + (checksum(seri) - 0x30 + 1) % 64));
      out += "\n\n";
    }
    else
      appendParameter(out, seri);
    out.push_back('\n');
    return out;
  }

  std::string parameterReply(const std::string& echo)
  {
    std::string out = echo + "\n00P\n";
    appendParameter(out, std::string("MODL:") + strings.model);
    appendParameter(out, "DMIN:20");
    appendParameter(out, "DMAX:5600");
    appendParameter(out, "ARES:1024");
    appendParameter(out, "AMIN:44");
    appendParameter(out, "AMAX:725");
    appendParameter(out, "AFRT:384");
    appendParameter(out, "SCAN:" + std::to_string(rpm));
    out.push_back('\n');
    return out;
  }

  std::string statusInfoReply(const std::string& echo, double now_s)
  {
    std::string out = echo + "\n00P\n";
    appendParameter(out, std::string("MODL:") + strings.model);
    appendParameter(out, std::string("LASR:") + (laser_on ? "ON" : "OFF"));
    if (speed_level == 0)
      appendParameter(out, "SCSP:Initial(600[rpm])<-Default setting by user");
    else
      appendParameter(out, "SCSP:Level " + std::to_string(speed_level) + "(" + std::to_string(rpm) + "[rpm])");
    appendParameter(out, "MESM:IDLE");
    if (baud == 19200)
      appendParameter(out, "SBPS:19200[bps]<-Default setting by user");
    else
      appendParameter(out, "SBPS:" + std::to_string(baud) + "[bps]");
    char hex[16];
    std::snprintf(hex, sizeof hex, "%06X", clockMs(now_s));  // hex on the URG-04LX (§8.1)
    appendParameter(out, std::string("TIME:") + hex);
    appendParameter(out, "STAT:Sensor works well.");
    out.push_back('\n');
    return out;
  }

  std::string timeReply(const std::string& echo, char code, double now_s)
  {
    switch (code)
    {
      case '0':
        if (mode == Mode::TmAdjust)
          return statusReply(echo, "02");
        stopMeasuring();
        mode = Mode::TmAdjust;
        return statusReply(echo, "00");
      case '1': {
        if (mode != Mode::TmAdjust)
          return statusReply(echo, "04");
        std::string out = echo + "\n00P\n";
        std::string t;
        appendEncoded(t, clockMs(now_s), 4);
        appendLineWithChecksum(out, t);
        out.push_back('\n');
        return out;
      }
      case '2':
        if (mode != Mode::TmAdjust)
          return statusReply(echo, "03");
        mode = Mode::Scip20;
        return statusReply(echo, "00");
      default: return statusReply(echo, "01");
    }
  }
};

UrgEmulator::UrgEmulator(UrgProfile profile, const UrgFaults& faults, UrgScanSource source, double now_s)
  : impl_(std::make_unique<Impl>(profile, faults, std::move(source), now_s))
{}

UrgEmulator::~UrgEmulator() = default;

std::string UrgEmulator::receive(std::string_view bytes, double now_s)
{
  Impl& s = *impl_;
  std::string out;
  s.advanceTo(now_s, out);
  s.last_now_s = now_s;
  for (const char c : bytes)
  {
    if (c == '\n' || c == '\r')
    {
      const bool crlf = c == '\n' && s.last_cr;
      s.last_cr = c == '\r';
      if (crlf)
        continue;
      std::string line;
      line.swap(s.input);
      if (s.gd_pending)
        s.queued.push_back(std::move(line));
      else
        out += s.handle(line, now_s);
      continue;
    }
    s.last_cr = false;
    if (s.input.size() >= MAX_INPUT_LINE)
      s.input.clear();
    s.input.push_back(c);
  }
  return out;
}

std::string UrgEmulator::advance(double now_s)
{
  std::string out;
  impl_->last_now_s = now_s;
  impl_->advanceTo(now_s, out);
  return out;
}

void UrgEmulator::powerCycle(double now_s) { impl_->boot(now_s); }

void UrgEmulator::setScanObserver(UrgScanObserver observer) { impl_->observer = std::move(observer); }

const UrgFaultCounters& UrgEmulator::faultCounters() const { return impl_->counters; }

std::uint32_t UrgEmulator::sensorClockMs(double now_s) const { return impl_->clockMs(now_s); }
}  // namespace rover_turn_assist::sim
