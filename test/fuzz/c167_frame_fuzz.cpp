// libFuzzer target: the C167 frame parser, payload decoders and the odometry (host side, also
// across session restarts and from a checkpoint made of the input's first bytes), and the emulated
// C167 answering arbitrary bytes, power cycles included (firmware side). Invariants: a valid frame
// re-encodes to its own bytes, decoders throw only DataError, the parser's buffer stays bounded,
// the odometry pose stays finite, the emulator never moves the rover beyond its limits.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "rover_turn_assist/base_protocol/frame.h"
#include "rover_turn_assist/base_protocol/messages.h"
#include "rover_turn_assist/base_protocol/odometry.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/vehicle_geometry.h"
#include "rover_turn_assist/sim/c167_emulator.h"

namespace bp = rover_turn_assist::base_protocol;

namespace
{
const rover_turn_assist::common::VehicleGeometry& geometry()
{
  static const auto g =
      rover_turn_assist::common::vehicleGeometryFromUrdfFile(RTA_SOURCE_DIR "/urdf/outdoor_merlin.urdf");
  return g;
}

void check(bool ok)
{
  if (!ok)
    std::abort();
}

void decode(const bp::Frame& f, bp::WheelOdometry& odometry, double t)
{
  try
  {
    switch (static_cast<bp::MessageId>(f.id))
    {
      case bp::MessageId::HELLO: bp::decodeHello(f.payload); break;
      case bp::MessageId::DRIVE: bp::decodeDrive(f.payload); break;
      case bp::MessageId::SEGMENT: bp::decodeSegment(f.payload); break;
      case bp::MessageId::SERVO: bp::decodeServo(f.payload); break;
      case bp::MessageId::ACK: bp::decodeAck(f.payload); break;
      case bp::MessageId::HELLO_ACK: bp::decodeHelloAck(f.payload); break;
      case bp::MessageId::NACK: bp::decodeNack(f.payload); break;
      case bp::MessageId::TELEMETRY: {
        const bp::Telemetry telemetry = bp::decodeTelemetry(f.payload);
        check(bp::encodePayload(telemetry) == f.payload);
        odometry.update(telemetry, t);
        const bp::PlanarPose& p = odometry.state().pose;
        check(std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad));
        break;
      }
      default: break;
    }
  }
  catch (const rover_turn_assist::DataError&)
  {
    check(bp::payloadSize(f.id).value_or(f.payload.size() + 1) != f.payload.size());
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
    return 0;
  // The first byte chooses the chunk size, so frames split at every position get exercised.
  const std::size_t chunk = 1 + data[0] % 32;
  const std::string input(reinterpret_cast<const char*>(data) + 1, size - 1);

  bp::FrameParser parser;
  bp::WheelOdometry odometry(geometry().track_m, geometry().wheelbase_m, 2000.0);
  std::vector<double> numbers(14);
  if (size >= 1 + sizeof(double) * numbers.size())
  {
    std::memcpy(numbers.data(), data + 1, sizeof(double) * numbers.size());
    try
    {
      odometry.resume(bp::decodeCheckpoint(numbers));
    }
    catch (const rover_turn_assist::DataError&)
    {}
  }
  rover_turn_assist::sim::C167Emulator emu(geometry(), nullptr, rover_turn_assist::sim::C167Options(),
                                           rover_turn_assist::sim::Pose2{}, 0.0);
  double t = 0.0;
  for (std::size_t at = 0; at < input.size(); at += chunk)
  {
    const std::string piece = input.substr(at, chunk);
    t += 0.01;
    // A rare chunk start (1 in 64) is a link loss for the host and a power cycle for the C167.
    if (static_cast<std::uint8_t>(piece[0]) % 64 == 63)
    {
      odometry.restartSession();
      emu.powerCycle(t);
    }
    parser.feed(piece);
    while (auto r = parser.next())
    {
      if (!r->valid)
        continue;
      check(r->frame.payload.size() <= bp::MAX_PAYLOAD);
      decode(r->frame, odometry, t);
    }
    check(parser.buffered() <= bp::FRAME_OVERHEAD + bp::MAX_PAYLOAD);
    bp::FrameParser replies;
    replies.feed(emu.receive(piece, t));
    replies.feed(emu.advance(t));
    while (auto r = replies.next())
      check(r->valid);  // the emulator only ever sends well-formed frames
    const auto truth = emu.truth();
    check(std::abs(truth.speed_mps) <= 0.5 + 1e-9);
    check(std::abs(truth.steering_rad) <= geometry().max_steering_rad + 1e-4);
    check(truth.tilt_rad >= geometry().tilt_min_rad - 0.01 && truth.tilt_rad <= geometry().tilt_max_rad + 0.01);
  }
  return 0;
}
