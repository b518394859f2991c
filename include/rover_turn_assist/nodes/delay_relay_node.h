#pragma once
/// @file delay_relay_node: relays topics of any type with a configurable one-way delay, so a
/// ground station sees the rover the way a distant operator would (Earth-Mars delay).
#include <ros/ros.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "rover_turn_assist/teleop/delay_queue.h"
#include "rover_turn_assist/teleop/delay_relay_config.h"
#include "rover_turn_assist/teleop/relay_rules.h"

namespace rover_turn_assist::nodes
{
/// A message of any type kept as its serialized bytes plus the type information from the
/// publisher's connection header, so the relay can republish it without knowing the type.
struct RawMessage
{
  std::string datatype;
  std::string md5sum;
  std::string definition;
  bool latching = false;
  std::vector<std::uint8_t> bytes;
};
using RawMessageConstPtr = boost::shared_ptr<const RawMessage>;

using teleop::DelayRelayConfig;

/// Subscribes every rule's input topic and republishes on its output after the rule's delay.
/// The output is advertised with the input's type (and latched if the input publisher latches)
/// once the first message arrives.
class DelayRelayNode
{
public:
  /// Reads the parameters (see docs/teleop.md) and subscribes.
  /// @throw ConfigError on an invalid parameter, before anything is subscribed.
  DelayRelayNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  DelayRelayNode(const DelayRelayNode&) = delete;
  DelayRelayNode& operator=(const DelayRelayNode&) = delete;

private:
  struct Channel
  {
    Channel(const teleop::RelayRule& r, std::size_t max_queue) : rule(r), queue(r.delay_s, max_queue) {}
    teleop::RelayRule rule;
    ros::Subscriber subscriber;
    ros::Publisher publisher;
    std::string datatype;  ///< empty until the first message advertised the output
    /// Messages due while the new output's subscribers are still connecting.
    std::vector<RawMessageConstPtr> held;
    ros::WallTime advertised_at;
    bool connecting = false;
    teleop::DelayQueue<RawMessageConstPtr> queue;
    std::uint64_t relayed = 0;
    std::uint64_t type_mismatches = 0;
    std::size_t reported_drops = 0;
  };

  void onMessage(Channel& channel, const RawMessageConstPtr& message);
  void publish(Channel& channel, const RawMessageConstPtr& message);
  void onTimer();
  /// @return true once every subscriber the master knows for the output is connected (or the
  ///         connection bound has passed), so the first messages are not lost.
  bool connected(Channel& channel) const;
  static double nowS();

  ros::NodeHandle nh_;
  std::vector<std::unique_ptr<Channel>> channels_;
  ros::SteadyTimer timer_;
  double connect_timeout_s_ = 2.0;
};
}  // namespace rover_turn_assist::nodes

namespace ros::message_traits
{
template <>
struct IsMessage<rover_turn_assist::nodes::RawMessage> : TrueType
{};
// "*" as the static value lets the subscription accept any publisher's type.
template <>
struct MD5Sum<rover_turn_assist::nodes::RawMessage>
{
  static const char* value(const rover_turn_assist::nodes::RawMessage& m) { return m.md5sum.c_str(); }
  static const char* value() { return "*"; }
};
template <>
struct DataType<rover_turn_assist::nodes::RawMessage>
{
  static const char* value(const rover_turn_assist::nodes::RawMessage& m) { return m.datatype.c_str(); }
  static const char* value() { return "*"; }
};
template <>
struct Definition<rover_turn_assist::nodes::RawMessage>
{
  static const char* value(const rover_turn_assist::nodes::RawMessage& m) { return m.definition.c_str(); }
  static const char* value() { return ""; }
};
}  // namespace ros::message_traits

namespace ros::serialization
{
template <>
struct Serializer<rover_turn_assist::nodes::RawMessage>
{
  template <typename Stream>
  static void write(Stream& stream, const rover_turn_assist::nodes::RawMessage& m)
  {
    if (!m.bytes.empty())
      std::memcpy(stream.advance(static_cast<std::uint32_t>(m.bytes.size())), m.bytes.data(), m.bytes.size());
  }
  template <typename Stream>
  static void read(Stream& stream, rover_turn_assist::nodes::RawMessage& m)
  {
    const std::uint32_t length = stream.getLength();
    m.bytes.resize(length);
    if (length > 0)
      std::memcpy(m.bytes.data(), stream.advance(length), length);
  }
  static std::uint32_t serializedLength(const rover_turn_assist::nodes::RawMessage& m)
  {
    return static_cast<std::uint32_t>(m.bytes.size());
  }
};

// The type information is only in the connection header, which roscpp hands over here before
// the bytes are read.
template <>
struct PreDeserialize<rover_turn_assist::nodes::RawMessage>
{
  static void notify(const PreDeserializeParams<rover_turn_assist::nodes::RawMessage>& params)
  {
    const auto& header = *params.connection_header;
    const auto get = [&header](const char* key) {
      const auto it = header.find(key);
      return it == header.end() ? std::string() : it->second;
    };
    params.message->datatype = get("type");
    params.message->md5sum = get("md5sum");
    params.message->definition = get("message_definition");
    params.message->latching = get("latching") == "1";
  }
};
}  // namespace ros::serialization
