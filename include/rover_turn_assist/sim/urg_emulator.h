#pragma once
/// @file Byte-exact SCIP 2.0 emulator of a Hokuyo URG-04LX (see shared/reference/scip2-urg04lx.md).
/// Pure state machine: no I/O, no threads, time supplied by the caller.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rover_turn_assist::sim
{
enum class UrgProfile
{
  Classic,  ///< URG-04LX FIRM 3.1.00, boots in SCIP 1.1
  Ug01      ///< URG-04LX-UG01 FIRM 3.4.03, boots in SCIP 2.0
};

/// Fault injection. Rates are probabilities per transmitted data line (or per reply).
struct UrgFaults
{
  double checksum_corruption_rate = 0.0;  ///< a data line gets a wrong sum character
  double truncation_rate = 0.0;           ///< a scan reply is cut short (no final empty line)
  double garbage_rate = 0.0;              ///< random bytes inserted between replies
  bool stuck_tm_mode = false;             ///< boots in TM adjust mode (a host must send TM2)
  bool stuck_streaming = false;           ///< boots streaming MD scans (a host must send QT)
  bool vv_quirk = false;                  ///< VV with an extra line break and a wrong SERI sum
  double clock_drift_ppm = 0.0;           ///< sensor clock rate error
  double initial_clock_ms = 0.0;          ///< timer value at power-up (to test the 24-bit wrap)
  std::uint32_t seed = 1;
};

/// What the fault injection did so far (tests compare a host's counters with these).
struct UrgFaultCounters
{
  std::uint64_t scans_sent = 0;          ///< scan replies transmitted (GD/GS and MD/MS)
  std::uint64_t corrupted_lines = 0;     ///< data lines sent with a wrong sum character
  std::uint64_t corrupted_scans = 0;     ///< scan replies with at least one corrupted line
  std::uint64_t truncated_replies = 0;   ///< scan replies cut short
  std::uint64_t garbage_insertions = 0;  ///< runs of random bytes inserted between replies
};

/// One scan's raw values for steps 0..768 (index = step): distance in mm (>= 20) or an error code.
using UrgRawScan = std::vector<std::uint32_t>;

/// Produces a scan. @param step0_time_s host time at which the beam passed step 0;
/// step s is measured at step0_time_s + s * 60 / (600 * 1024) (scaled by CR).
using UrgScanSource = std::function<void(double step0_time_s, UrgRawScan& out)>;

/// Called with every scan as sent (sensor timestamp in ms, raw values 0..768) before fault injection.
using UrgScanObserver = std::function<void(std::uint32_t sensor_timestamp_ms, const UrgRawScan& raw)>;

class UrgEmulator
{
public:
  UrgEmulator(UrgProfile profile, const UrgFaults& faults, UrgScanSource source, double now_s);
  ~UrgEmulator();
  UrgEmulator(const UrgEmulator&) = delete;
  UrgEmulator& operator=(const UrgEmulator&) = delete;

  /// Bytes from the host at host time now_s. @return the sensor's reply bytes (possibly empty;
  /// a command line is answered once its terminator arrives).
  std::string receive(std::string_view bytes, double now_s);
  /// Advance the sensor to now_s. @return streamed MD/MS scan messages that became due.
  std::string advance(double now_s);
  /// Power-cycle (unplug and replug): back to the boot state of the profile, timer restarted.
  void powerCycle(double now_s);
  void setScanObserver(UrgScanObserver observer);
  /// Counters of the injected faults since construction (not reset by powerCycle()).
  const UrgFaultCounters& faultCounters() const;
  /// Sensor clock [ms, 24 bits] at host time now_s (what TM1 would report).
  std::uint32_t sensorClockMs(double now_s) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
}  // namespace rover_turn_assist::sim
