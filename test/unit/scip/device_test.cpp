#include <gtest/gtest.h>

#include "fake_streams.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/scip/codec.h"
#include "rover_turn_assist/scip/device.h"

namespace rover_turn_assist::scip
{
namespace
{
using sim::UrgFaults;
using sim::UrgProfile;
using test::EmulatorStream;
using test::ScriptedStream;

sim::UrgScanSource rampSource()
{
  return [](double, sim::UrgRawScan& raw) {
    for (std::size_t s = 0; s < raw.size(); ++s)
      raw[s] = 100 + static_cast<std::uint32_t>(s) * 5;
  };
}

HostClock clockOf(EmulatorStream& s)
{
  return [&s] { return s.now(); };
}

// Commands the host wrote, one per line.
std::vector<std::string> commands(const std::string& written)
{
  std::vector<std::string> out;
  std::string cur;
  for (const char c : written)
  {
    if (c == '\n')
    {
      if (!cur.empty())
        out.push_back(cur);
      cur.clear();
    }
    else
      cur.push_back(c);
  }
  return out;
}

// Replies of a real classic URG-04LX (§8.1) plus the real GD capture.
void scriptRealSensor(ScriptedStream& s)
{
  s.setReply("QT", "QT\n00P\n\n");
  s.setReply("RS", "RS\n00P\n\n");
  s.setReply("BM", "BM\n02R\n\n");
  s.setReply("VV",
             "VV\n00P\nVEND:Hokuyo Automatic Co.,Ltd.;[\nPROD:SOKUIKI Sensor URG-04LX;[\n"
             "FIRM:3.1.00(18/Jan./2007);`\nPROT:SCIP 2.0;N\nSERI:H0614967;V\n\n");
  s.setReply("PP",
             "PP\n00P\nMODL:URG-04LX(Hokuyo Automatic Co.,Ltd.);N\nDMIN:20;4\nDMAX:5600;_\nARES:1024;\\\n"
             "AMIN:44;7\nAMAX:725;o\nAFRT:384;6\nSCAN:600;e\n\n");
  s.setReply("II",
             "II\n00P\nMODL:URG-04LX(Hokuyo Automatic Co.,Ltd.);N\nLASR:OFF;7\n"
             "SCSP:Initial(600[rpm])<-Default setting by user;A\nMESM:IDLE;:\n"
             "SBPS:19200[bps]<-Default setting by user;A\nTIME:081615;N\nSTAT:Sensor works well.;8\n\n");
  s.setReply("GD0044072501", test::readCapture());
}
}  // namespace

TEST(ScipDevice, OpensAScriptedRealSensorAndDecodesTheCapture)
{
  ScriptedStream s;
  scriptRealSensor(s);
  Device dev(s, DeviceConfig(), [&s] { return s.now(); });
  EXPECT_EQ(dev.parameters().model, "URG-04LX(Hokuyo Automatic Co.,Ltd.)");
  EXPECT_EQ(dev.parameters().amin, 44);
  EXPECT_EQ(dev.parameters().amax, 725);
  EXPECT_EQ(dev.parameters().afrt, 384);
  EXPECT_EQ(dev.parameters().dmax_mm, 5600);
  EXPECT_EQ(dev.version().serial, "H0614967");
  EXPECT_EQ(dev.version().firmware, "3.1.00(18/Jan./2007)");
  EXPECT_TRUE(dev.version().serial_checksum_ok);
  EXPECT_TRUE(dev.status().sensorWorksWell());
  EXPECT_EQ(dev.status().fields.at("TIME"), "081615");
  const RawScan scan = dev.grabScan(ScanRequest());
  EXPECT_EQ(scan.timestamp_ms, 11149560u);
  ASSERT_EQ(scan.values.size(), 682u);
  EXPECT_EQ(scan.values[384 - 44], 293u);
  EXPECT_EQ(scan.values[21], 3505u);
}

TEST(ScipDevice, HandshakeWithUg01NeverProbesIntensityOrMultiEcho)
{
  EmulatorStream s(UrgProfile::Ug01);
  Device dev(s, DeviceConfig(), clockOf(s));
  EXPECT_FALSE(dev.bootedInScip11());
  EXPECT_EQ(dev.parameters().model, "URG-04LX-UG01(Simple-URG)(Hokuyo Automatic Co.,Ltd.)");
  EXPECT_EQ(dev.version().serial, "H1620274");
  const auto cmds = commands(s.written());
  EXPECT_EQ(cmds, (std::vector<std::string>{"QT", "RS", "PP", "VV", "II"}));
}

TEST(ScipDevice, SwitchesAClassicSensorFromScip11)
{
  EmulatorStream s(UrgProfile::Classic);
  Device dev(s, DeviceConfig(), clockOf(s));
  EXPECT_TRUE(dev.bootedInScip11());
  EXPECT_EQ(dev.version().serial, "H0614967");
  const auto cmds = commands(s.written());
  ASSERT_GE(cmds.size(), 3u);
  EXPECT_EQ(cmds[0], "QT");
  EXPECT_EQ(cmds[1], "SCIP2.0");
  EXPECT_EQ(cmds[2], "QT");
}

TEST(ScipDevice, RecoversFromTmModeAndFromStreaming)
{
  UrgFaults tm;
  tm.stuck_tm_mode = true;
  EmulatorStream s1(UrgProfile::Ug01, tm);
  Device d1(s1, DeviceConfig(), clockOf(s1));
  EXPECT_TRUE(d1.recoveredFromTmMode());
  UrgFaults streaming;
  streaming.stuck_streaming = true;
  EmulatorStream s2(UrgProfile::Ug01, streaming, rampSource());
  s2.sleep(0.35);  // scans already in flight before the host opens the port
  Device d2(s2, DeviceConfig(), clockOf(s2));
  EXPECT_TRUE(d2.wasStreaming());
  EXPECT_EQ(d2.parameters().scan_rpm, 600);
}

TEST(ScipDevice, ToleratesTheVvQuirk)
{
  UrgFaults f;
  f.vv_quirk = true;
  EmulatorStream s(UrgProfile::Classic, f, rampSource());
  Device dev(s, DeviceConfig(), clockOf(s));
  EXPECT_EQ(dev.version().serial, "H0614967");
  EXPECT_FALSE(dev.version().serial_checksum_ok);
  EXPECT_TRUE(dev.status().sensorWorksWell());  // the stray line break did not derail II
  const auto cmds = commands(s.written());
  EXPECT_EQ(std::count(cmds.begin(), cmds.end(), "VV"), 1);
}

TEST(ScipDevice, StreamsScansWithAdvancingTimestamps)
{
  EmulatorStream s(UrgProfile::Ug01, {}, rampSource());
  Device dev(s, DeviceConfig(), clockOf(s));
  ClockOffsetEstimator est;
  dev.synchronizeClock(est);
  EXPECT_TRUE(est.synchronized());
  EXPECT_LE(est.syncErrorBoundS(), 0.0021);
  dev.startStreaming(ScanRequest());
  std::uint32_t last_ts = 0;
  for (int i = 0; i < 20; ++i)
  {
    const RawScan scan = dev.readScan(1.0);
    ASSERT_EQ(scan.values.size(), 682u);
    EXPECT_EQ(scan.values[0], 100u + 44 * 5);
    EXPECT_EQ(scan.values[681], 100u + 725 * 5);
    if (i > 0)
    {
      EXPECT_EQ(scan.timestamp_ms - last_ts, 100u);
    }
    last_ts = scan.timestamp_ms;
    bool reset = true;
    const double step0 = est.observeScan(scan.timestamp_ms, scan.host_receipt_s, reset);
    EXPECT_FALSE(reset);
    // The emulator sends a scan once step 768 has been swept: 75.1 ms after step 0.
    EXPECT_NEAR(scan.host_receipt_s - step0, 0.0751, 0.003);
  }
  dev.stopStreaming();
  EXPECT_THROW(dev.readScan(0.5), ProtocolError);
}

TEST(ScipDevice, ClusterAndTwoCharacterScans)
{
  EmulatorStream s(UrgProfile::Ug01, {}, rampSource());
  Device dev(s, DeviceConfig(), clockOf(s));
  ScanRequest r;
  r.start_step = 100;
  r.end_step = 200;
  r.cluster = 4;
  r.two_char = true;
  dev.startStreaming(r);
  const RawScan scan = dev.readScan(1.0);
  ASSERT_EQ(scan.values.size(), 26u);
  EXPECT_EQ(scan.values[0], 600u);    // min of steps 100..103
  EXPECT_EQ(scan.values[25], 1100u);  // the partial last group: step 200
  EXPECT_EQ(scan.cluster, 4);
}

TEST(ScipDevice, RejectsRequestsOutsidePp)
{
  EmulatorStream s(UrgProfile::Ug01);
  Device dev(s, DeviceConfig(), clockOf(s));
  ScanRequest r;
  r.start_step = 10;
  EXPECT_THROW(dev.startStreaming(r), ConfigError);
  r = ScanRequest();
  r.end_step = 768;
  EXPECT_THROW(dev.startStreaming(r), ConfigError);
  r = ScanRequest();
  r.cluster = 0;
  EXPECT_THROW(dev.startStreaming(r), ConfigError);
}

TEST(ScipDevice, CorruptScansAreDroppedWholeAndCounted)
{
  UrgFaults f;
  f.checksum_corruption_rate = 0.02;
  f.seed = 11;
  EmulatorStream s(UrgProfile::Ug01, f, rampSource());
  Device dev(s, DeviceConfig(), clockOf(s));
  dev.startStreaming(ScanRequest());
  int good = 0, dropped = 0;
  for (int i = 0; i < 100; ++i)
  {
    try
    {
      const RawScan scan = dev.readScan(1.0);
      ++good;
      for (std::size_t k = 0; k < scan.values.size(); ++k)
        ASSERT_EQ(scan.values[k], 100u + (44 + k) * 5);
    }
    catch (const ChecksumError&)
    {
      ++dropped;
    }
  }
  EXPECT_GT(dropped, 0);
  EXPECT_EQ(good + dropped, 100);
  EXPECT_EQ(static_cast<std::uint64_t>(dropped), s.emulator().faultCounters().corrupted_scans);
  EXPECT_EQ(dev.counters().checksum_errors, static_cast<std::size_t>(dropped));
}

TEST(ScipDevice, TruncationAndGarbageAreRecovered)
{
  UrgFaults f;
  f.truncation_rate = 0.1;
  f.garbage_rate = 0.2;
  f.seed = 5;
  EmulatorStream s(UrgProfile::Ug01, f, rampSource());
  // Garbage may hit the handshake replies too; a real host retries the open.
  std::unique_ptr<Device> dev;
  for (int attempt = 0; attempt < 5 && !dev; ++attempt)
  {
    try
    {
      dev = std::make_unique<Device>(s, DeviceConfig(), clockOf(s));
      dev->startStreaming(ScanRequest());
    }
    catch (const DeviceError&)
    {
      dev.reset();
    }
  }
  ASSERT_TRUE(dev);
  int good = 0, failed = 0;
  while (good < 100 && failed < 100)
  {
    try
    {
      const RawScan scan = dev->readScan(1.0);
      ++good;
      for (std::size_t k = 0; k < scan.values.size(); ++k)
        ASSERT_EQ(scan.values[k], 100u + (44 + k) * 5);
    }
    catch (const ChecksumError&)
    {
      ++failed;
    }
    catch (const ProtocolError&)
    {
      ++failed;
    }
  }
  EXPECT_EQ(good, 100);
  EXPECT_GT(failed, 0);
  EXPECT_GT(dev->counters().truncated_replies, 0u);
}

TEST(ScipDevice, SilenceIsATimeoutAndUnplugAnIoError)
{
  ScriptedStream silent;
  EXPECT_THROW(Device(silent, DeviceConfig(), [&silent] { return silent.now(); }), TimeoutError);
  EmulatorStream s(UrgProfile::Ug01, {}, rampSource());
  Device dev(s, DeviceConfig(), clockOf(s));
  dev.startStreaming(ScanRequest());
  dev.readScan(1.0);
  s.unplug();
  EXPECT_THROW(dev.readScan(1.0), IoError);
}

TEST(ScipDevice, ParameterParsingRejectsMissingAndCorruptKeys)
{
  const std::vector<std::string> pp = {"MODL:URG-04LX(Hokuyo Automatic Co.,Ltd.);N",
                                       "DMIN:20;4",
                                       "DMAX:5600;_",
                                       "ARES:1024;\\",
                                       "AMIN:44;7",
                                       "AMAX:725;o",
                                       "AFRT:384;6",
                                       "SCAN:600;e"};
  EXPECT_NO_THROW(parseParameters(pp, false));
  auto missing = pp;
  missing.pop_back();
  EXPECT_THROW(parseParameters(missing, false), ProtocolError);
  auto corrupt = pp;
  corrupt[2] = "DMAX:5600;`";
  EXPECT_THROW(parseParameters(corrupt, true), ChecksumError);
  auto implausible = pp;
  implausible[6] = "AFRT:999;" + std::string(1, checksum("AFRT:999"));
  EXPECT_THROW(parseParameters(implausible, false), ProtocolError);
}
}  // namespace rover_turn_assist::scip
