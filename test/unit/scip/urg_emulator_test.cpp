#include <gtest/gtest.h>

#include "fake_streams.h"
#include "rover_turn_assist/scip/codec.h"
#include "rover_turn_assist/sim/urg_emulator.h"

namespace rover_turn_assist::sim
{
namespace
{
std::vector<std::uint32_t> captureValues()
{
  const std::string bytes = scip::test::readCapture();
  std::string data;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < bytes.size())
  {
    const std::size_t lf = bytes.find('\n', pos);
    const std::string line = bytes.substr(pos, lf - pos);
    if (line_no >= 3 && !line.empty())
      data.append(line, 0, line.size() - 1);
    pos = lf + 1;
    ++line_no;
  }
  std::vector<std::uint32_t> v;
  scip::decodeValues(data, 3, v);
  return v;
}

UrgScanSource constantSource(std::uint32_t mm)
{
  return [mm](double, UrgRawScan& raw) { std::fill(raw.begin(), raw.end(), mm); };
}

std::vector<std::string> lines(const std::string& bytes)
{
  std::vector<std::string> out;
  std::string cur;
  for (const char c : bytes)
  {
    if (c == '\n')
    {
      out.push_back(cur);
      cur.clear();
    }
    else
      cur.push_back(c);
  }
  return out;
}
}  // namespace

TEST(UrgEmulator, GoldenCaptureIsReproducedByteForByte)
{
  const auto values = captureValues();
  ASSERT_EQ(values.size(), 682u);
  UrgFaults faults;
  faults.initial_clock_ms = 11149560;
  UrgEmulator emu(
      UrgProfile::Ug01, faults,
      [&](double, UrgRawScan& raw) { std::copy(values.begin(), values.end(), raw.begin() + 44); }, 0.0);
  EXPECT_EQ(emu.receive("BM\n", 0.0), "BM\n00P\n\n");
  std::string out = emu.receive("GD0044072501\n", 0.0);
  out += emu.advance(0.2);
  EXPECT_EQ(out, scip::test::readCapture());
}

TEST(UrgEmulator, ClassicBootsInScip11AndSwitches)
{
  UrgEmulator emu(UrgProfile::Classic, {}, nullptr, 0.0);
  EXPECT_EQ(emu.receive("QT\n", 0.0), "QT\nE\n\n");
  EXPECT_EQ(emu.receive("SCIP2.0\n", 0.0), "SCIP2.0\n0\n\n");
  EXPECT_EQ(emu.receive("QT\n", 0.0), "QT\n00P\n\n");
  EXPECT_EQ(emu.receive("SCIP2.0\n", 0.0), "SCIP2.0\n0Ee\n\n");
  emu.powerCycle(1.0);
  EXPECT_EQ(emu.receive("QT\n", 1.0), "QT\nE\n\n");
}

TEST(UrgEmulator, Ug01AnswersScip20With0E)
{
  UrgEmulator emu(UrgProfile::Ug01, {}, nullptr, 0.0);
  EXPECT_EQ(emu.receive("SCIP2.0\n", 0.0), "SCIP2.0\n0Ee\n\n");
}

TEST(UrgEmulator, ClassicVvPpIiAreTheRealStrings)
{
  UrgEmulator emu(UrgProfile::Classic, {}, nullptr, 0.0);
  emu.receive("SCIP2.0\n", 0.0);
  EXPECT_EQ(emu.receive("VV\n", 0.0),
            "VV\n00P\nVEND:Hokuyo Automatic Co.,Ltd.;[\nPROD:SOKUIKI Sensor URG-04LX;[\n"
            "FIRM:3.1.00(18/Jan./2007);`\nPROT:SCIP 2.0;N\nSERI:H0614967;V\n\n");
  EXPECT_EQ(emu.receive("PP\n", 0.0),
            "PP\n00P\nMODL:URG-04LX(Hokuyo Automatic Co.,Ltd.);N\nDMIN:20;4\nDMAX:5600;_\nARES:1024;\\\n"
            "AMIN:44;7\nAMAX:725;o\nAFRT:384;6\nSCAN:600;e\n\n");
  // TIME is the clock in hex: 0x081615 ms after power-up, as in the real reply.
  EXPECT_EQ(emu.receive("II\n", 0x081615 / 1000.0 + 0.0005),
            "II\n00P\nMODL:URG-04LX(Hokuyo Automatic Co.,Ltd.);N\nLASR:OFF;7\n"
            "SCSP:Initial(600[rpm])<-Default setting by user;A\nMESM:IDLE;:\n"
            "SBPS:19200[bps]<-Default setting by user;A\nTIME:081615;N\nSTAT:Sensor works well.;8\n\n");
}

TEST(UrgEmulator, Ug01VvAndVvQuirk)
{
  UrgEmulator emu(UrgProfile::Ug01, {}, nullptr, 0.0);
  const auto vv = lines(emu.receive("VV\n", 0.0));
  ASSERT_EQ(vv.size(), 8u);
  EXPECT_EQ(vv[3], "PROD:SOKUIKI Sensor URG-04LX-UG01(Simple-URG);[");
  EXPECT_EQ(vv[4], "FIRM:3.4.03(17/Dec./2012);T");
  EXPECT_EQ(vv[6], "SERI:H1620274;K");
  UrgFaults quirk;
  quirk.vv_quirk = true;
  UrgEmulator bad(UrgProfile::Ug01, quirk, nullptr, 0.0);
  const std::string reply = bad.receive("VV\n", 0.0);
  EXPECT_EQ(reply.substr(reply.size() - 3), "\n\n\n");
  const auto q = lines(reply);
  EXPECT_FALSE(scip::hasValidParameterChecksum(q[6], true));
}

TEST(UrgEmulator, LaserStateStatuses)
{
  UrgEmulator emu(UrgProfile::Ug01, {}, constantSource(1000), 0.0);
  EXPECT_EQ(emu.receive("GD0044072501\n", 0.0), "GD0044072501\n10Q\n\n");
  EXPECT_EQ(emu.receive("BM\n", 0.0), "BM\n00P\n\n");
  EXPECT_EQ(emu.receive("BM;tag1\n", 0.0), "BM;tag1\n02R\n\n");
  EXPECT_EQ(emu.receive("QT\n", 0.0), "QT\n00P\n\n");
  EXPECT_EQ(emu.receive("GS0044072501\n", 0.0), "GS0044072501\n10Q\n\n");
}

TEST(UrgEmulator, TimeAdjustMode)
{
  UrgEmulator emu(UrgProfile::Ug01, {}, nullptr, 0.0);
  EXPECT_EQ(emu.receive("TM1\n", 0.0), "TM1\n04T\n\n");
  EXPECT_EQ(emu.receive("TM2\n", 0.0), "TM2\n03S\n\n");
  EXPECT_EQ(emu.receive("TM0\n", 0.0), "TM0\n00P\n\n");
  EXPECT_EQ(emu.receive("TM0\n", 0.0), "TM0\n02R\n\n");
  EXPECT_EQ(emu.receive("QT\n", 0.0), "QT\n0Ee\n\n");
  const auto tm1 = lines(emu.receive("TM1\n", 1.5));
  ASSERT_EQ(tm1.size(), 4u);
  EXPECT_EQ(scip::decodeValue(tm1[2].substr(0, 4)), 1500u);
  EXPECT_TRUE(scip::hasValidChecksum(tm1[2]));
  EXPECT_EQ(emu.receive("TM3\n", 0.0), "TM3\n01Q\n\n");
  EXPECT_EQ(emu.receive("TM2\n", 0.0), "TM2\n00P\n\n");
  UrgFaults stuck;
  stuck.stuck_tm_mode = true;
  UrgEmulator s(UrgProfile::Classic, stuck, nullptr, 0.0);
  EXPECT_EQ(s.receive("QT\n", 0.0), "QT\n0Ee\n\n");
}

TEST(UrgEmulator, MalformedCommandsGetTheSensorsStatuses)
{
  UrgEmulator emu(UrgProfile::Ug01, {}, nullptr, 0.0);
  EXPECT_EQ(emu.receive("XX\n", 0.0), "XX\n0Ee\n\n");
  EXPECT_EQ(emu.receive("ME0044072501000\n", 0.0), "ME0044072501000\n0Ee\n\n");
  EXPECT_EQ(emu.receive("GD00440725\n", 0.0), "GD00440725\n0Cc\n\n");
  EXPECT_EQ(emu.receive("BMX\n", 0.0), "BMX\n0Dd\n\n");
  EXPECT_EQ(emu.receive("BM;01234567890123456\n", 0.0), "BM;01234567890123456\n0Gg\n\n");
  EXPECT_EQ(emu.receive("BM;a-b\n", 0.0), "BM;a-b\n0Hh\n\n");
  EXPECT_EQ(emu.receive("\n", 0.0), "");
  EXPECT_EQ(emu.receive("QT\r\n", 0.0), "QT\n00P\n\n");
  emu.receive("BM\n", 0.0);
  EXPECT_EQ(emu.receive("GDx044072501\n", 0.0), "GDx044072501\n01Q\n\n");
  EXPECT_EQ(emu.receive("GD0044x72501\n", 0.0), "GD0044x72501\n02R\n\n");
  EXPECT_EQ(emu.receive("GD004407250x\n", 0.0), "GD004407250x\n03S\n\n");
  EXPECT_EQ(emu.receive("GD0044076901\n", 0.0), "GD0044076901\n04T\n\n");
  EXPECT_EQ(emu.receive("GD0100005001\n", 0.0), "GD0100005001\n05U\n\n");
  EXPECT_EQ(emu.receive("MD00440725010x0\n", 0.0), "MD00440725010x0\n07W\n\n");
  EXPECT_EQ(emu.receive("MD0044072501x00\n", 0.0), "MD0044072501x00\n06V\n\n");
  EXPECT_EQ(emu.receive("SS123456\n", 0.0), "SS123456\n02R\n\n");
  EXPECT_EQ(emu.receive("SS019200\n", 0.0), "SS019200\n03S\n\n");
  EXPECT_EQ(emu.receive("SS115200\n", 0.0), "SS115200\n00P\n\n");
  EXPECT_EQ(emu.receive("SS11520x\n", 0.0), "SS11520x\n01Q\n\n");
}

TEST(UrgEmulator, StreamingCountdownIntervalAndLaserOff)
{
  int generated = 0;
  UrgEmulator emu(
      UrgProfile::Ug01, {},
      [&](double, UrgRawScan& raw) {
        ++generated;
        std::fill(raw.begin(), raw.end(), 1000);
      },
      0.0);
  EXPECT_EQ(emu.receive("MD0044072501103;x\n", 0.01), "MD0044072501103;x\n00P\n\n");
  std::string out;
  for (double t = 0.01; t < 1.0; t += 0.005)
    out += emu.advance(t);
  const auto l = lines(out);
  std::vector<std::string> echoes;
  for (std::size_t i = 0; i < l.size(); ++i)
    if (i == 0 || l[i - 1].empty())
      echoes.push_back(l[i]);
  // 3 scans, every other one (interval 1), countdown 02, 01, 00; then the laser is off.
  EXPECT_EQ(echoes, (std::vector<std::string>{"MD0044072501102;x", "MD0044072501101;x", "MD0044072501100;x"}));
  EXPECT_EQ(l[1], "99b");
  EXPECT_EQ(emu.receive("GD0044072501\n", 1.0), "GD0044072501\n10Q\n\n");
  EXPECT_EQ(generated, 5);
}

TEST(UrgEmulator, ClusterTakesTheMinimumValidValueAndMsCaps)
{
  UrgEmulator emu(
      UrgProfile::Ug01, {},
      [](double, UrgRawScan& raw) {
        for (std::size_t s = 0; s < raw.size(); ++s)
          raw[s] = s % 3 == 0 ? 7 : 5000 + static_cast<std::uint32_t>(s);
      },
      0.0);
  emu.receive("BM\n", 0.0);
  std::string out = emu.receive("GD0045005003\n", 0.0) + emu.advance(0.2);
  auto l = lines(out);
  ASSERT_EQ(l.size(), 5u);
  // steps 45 (code 7), 46, 47 -> 5046; steps 48 (code 7) .. 50 -> 5049
  EXPECT_EQ(l[3], scip::encodeValue(5046, 3) + scip::encodeValue(5049, 3) +
                      scip::checksum(scip::encodeValue(5046, 3) + scip::encodeValue(5049, 3)));
  out = emu.receive("GS0048004801\n", 0.2);
  l = lines(out);
  ASSERT_EQ(l.size(), 5u);
  EXPECT_EQ(l[3].substr(0, 2), scip::encodeValue(7, 2));
  out = emu.receive("GS0049004901\n", 0.2);
  l = lines(out);
  EXPECT_EQ(l[3].substr(0, 2), scip::encodeValue(4095, 2));
}

TEST(UrgEmulator, ClockWrapsDriftsAndResets)
{
  UrgFaults f;
  f.initial_clock_ms = 16777215.0 - 50.0;
  f.clock_drift_ppm = 1000.0;
  UrgEmulator emu(UrgProfile::Ug01, f, nullptr, 10.0);
  EXPECT_EQ(emu.sensorClockMs(10.0), 16777165u);
  EXPECT_EQ(emu.sensorClockMs(10.1), 49u);  // 100.1 ms later, wrapped
  EXPECT_EQ(emu.receive("RS\n", 20.0), "RS\n00P\n\n");
  EXPECT_EQ(emu.sensorClockMs(21.0005), 1001u);  // 1000.5 ms at +1000 ppm
}

TEST(UrgEmulator, FaultInjectionIsCounted)
{
  UrgFaults f;
  f.checksum_corruption_rate = 0.05;
  f.seed = 3;
  UrgEmulator emu(UrgProfile::Ug01, f, constantSource(1234), 0.0);
  emu.receive("MD0044072501000\n", 0.0);
  std::string out;
  for (double t = 0.0; t < 10.0; t += 0.01)
    out += emu.advance(t);
  const auto& c = emu.faultCounters();
  EXPECT_GE(c.scans_sent, 98u);
  EXPECT_GT(c.corrupted_scans, 0u);
  std::size_t bad = 0;
  for (const auto& l : lines(out))
    if (l.size() > 1 && l != "MD0044072501000" && l != "99b" && !scip::hasValidChecksum(l))
      ++bad;
  EXPECT_EQ(bad, c.corrupted_lines);
}

TEST(UrgEmulator, StuckStreamingBootsStreaming)
{
  UrgFaults f;
  f.stuck_streaming = true;
  UrgEmulator emu(UrgProfile::Classic, f, constantSource(500), 0.0);
  const std::string out = emu.advance(0.5);
  EXPECT_EQ(out.substr(0, 20), "MD0044072501000\n99b\n");
  EXPECT_EQ(emu.receive("QT\n", 0.5), "QT\n00P\n\n");
  EXPECT_EQ(emu.advance(1.0), "");
}
}  // namespace rover_turn_assist::sim
