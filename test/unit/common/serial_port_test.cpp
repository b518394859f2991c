#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/serial_port.h"

using rover_turn_assist::IoError;
using rover_turn_assist::common::PtyMaster;
using rover_turn_assist::common::SerialPort;

namespace
{
std::string linkPath() { return "/tmp/rta_serial_test_" + std::to_string(::getpid()); }
}  // namespace

TEST(SerialPort, RoundTripThroughAPty)
{
  PtyMaster master(linkPath());
  SerialPort port(master.linkPath(), 115200);
  port.write("QT\n");
  char buf[16];
  std::size_t n = 0;
  for (int i = 0; i < 100 && n == 0; ++i)
  {
    n = master.readSome(buf, sizeof buf);
    if (n == 0)
      ::usleep(1000);
  }
  EXPECT_EQ(std::string(buf, n), "QT\n");
  master.writeAll("QT\n00P\n\n");
  char in[16];
  const std::size_t m = port.read(in, sizeof in, 1.0);
  EXPECT_EQ(std::string(in, m), "QT\n00P\n\n");
  EXPECT_EQ(port.read(in, sizeof in, 0.01), 0u);
}

TEST(SerialPort, SecondOpenIsRefusedByTheLock)
{
  PtyMaster master(linkPath());
  SerialPort port(master.linkPath(), 19200);
  EXPECT_THROW(SerialPort(master.linkPath(), 19200), IoError);
}

TEST(SerialPort, ClosedMasterIsAHangUp)
{
  auto master = std::make_unique<PtyMaster>(linkPath());
  SerialPort port(master->linkPath(), 19200);
  master.reset();
  char buf[8];
  EXPECT_THROW(port.read(buf, sizeof buf, 0.5), IoError);
}

TEST(SerialPort, MissingDeviceNamesThePath)
{
  try
  {
    SerialPort port("/dev/does_not_exist_rta", 19200);
    FAIL() << "opened a missing device";
  }
  catch (const IoError& e)
  {
    EXPECT_NE(std::string(e.what()).find("/dev/does_not_exist_rta"), std::string::npos);
  }
}
