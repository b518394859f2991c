#include "rover_turn_assist/nodes/delay_relay_node.h"

#include <chrono>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/common/validate.h"
#include "rover_turn_assist/nodes/params.h"

namespace rover_turn_assist::nodes
{
namespace
{
std::vector<std::string> stringList(const ros::NodeHandle& pnh, const std::string& key)
{
  std::vector<std::string> values;
  if (pnh.hasParam(key) && !pnh.getParam(key, values))
    throw ConfigError("~" + key + " must be a list of topic names");
  return values;
}

std::string structString(XmlRpc::XmlRpcValue& entry, const char* key, int index)
{
  if (!entry.hasMember(key) || entry[key].getType() != XmlRpc::XmlRpcValue::TypeString)
    throw ConfigError("~topics[" + std::to_string(index) + "]." + key + " must be a string");
  return static_cast<std::string>(entry[key]);
}

std::vector<teleop::RelayRule> rulesFromParams(const ros::NodeHandle& pnh, double default_delay_s)
{
  std::vector<teleop::RelayRule> rules;
  XmlRpc::XmlRpcValue topics;
  if (pnh.getParam("topics", topics))
  {
    if (topics.getType() != XmlRpc::XmlRpcValue::TypeArray)
      throw ConfigError("~topics must be a list of {input, output, delay_s}");
    for (int i = 0; i < topics.size(); ++i)
    {
      XmlRpc::XmlRpcValue& entry = topics[i];
      if (entry.getType() != XmlRpc::XmlRpcValue::TypeStruct)
        throw ConfigError("~topics[" + std::to_string(i) + "] must be a dictionary {input, output, delay_s}");
      for (auto it = entry.begin(); it != entry.end(); ++it)
        if (it->first != "input" && it->first != "output" && it->first != "delay_s")
          throw ConfigError("~topics[" + std::to_string(i) + "] has an unknown key '" + it->first + "'");
      teleop::RelayRule rule{structString(entry, "input", i), structString(entry, "output", i), default_delay_s};
      if (entry.hasMember("delay_s"))
      {
        XmlRpc::XmlRpcValue& delay = entry["delay_s"];
        if (delay.getType() == XmlRpc::XmlRpcValue::TypeDouble)
          rule.delay_s = static_cast<double>(delay);
        else if (delay.getType() == XmlRpc::XmlRpcValue::TypeInt)
          rule.delay_s = static_cast<int>(delay);
        else
          throw ConfigError("~topics[" + std::to_string(i) + "].delay_s must be a number");
      }
      rules.push_back(rule);
    }
  }
  const std::string operator_ns = param<std::string>(pnh, "operator_ns", "");
  const auto uplink = stringList(pnh, "uplink");
  const auto downlink = stringList(pnh, "downlink");
  if (!operator_ns.empty())
  {
    const auto two_way = teleop::twoWayRules(operator_ns, uplink, downlink, default_delay_s);
    rules.insert(rules.end(), two_way.begin(), two_way.end());
  }
  else if (!uplink.empty() || !downlink.empty())
  {
    throw ConfigError("~uplink/~downlink need ~operator_ns");
  }
  return rules;
}

DelayRelayConfig readConfig(const ros::NodeHandle& pnh)
{
  rejectUnknownParams(pnh, {"delay_s", "topics", "operator_ns", "uplink", "downlink", "max_queue", "poll_rate_hz",
                            "connect_timeout_s"});
  DelayRelayConfig c;
  readParam(pnh, "delay_s", c.delay_s);
  readParam(pnh, "max_queue", c.max_queue);
  readParam(pnh, "poll_rate_hz", c.poll_rate_hz);
  readParam(pnh, "connect_timeout_s", c.connect_timeout_s);
  common::requireNonNegative(c.delay_s, "parameter ~delay_s");  // the default of every rule read next
  c.rules = rulesFromParams(pnh, c.delay_s);
  c.validate();
  return c;
}
}  // namespace

DelayRelayNode::DelayRelayNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh)
{
  const DelayRelayConfig config = readConfig(pnh);
  connect_timeout_s_ = config.connect_timeout_s;
  for (const auto& rule : config.rules)
  {
    channels_.push_back(std::make_unique<Channel>(rule, static_cast<std::size_t>(config.max_queue)));
    Channel& channel = *channels_.back();
    // queue_size 0 (unbounded) in roscpp: the delay queue is the one place that bounds and counts.
    const boost::function<void(const RawMessageConstPtr&)> callback = [this, &channel](const RawMessageConstPtr& m) {
      onMessage(channel, m);
    };
    channel.subscriber =
        nh_.subscribe<RawMessage>(rule.input, 0, callback, ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    ROS_INFO("delay_relay: %s -> %s, delay %.3f s", nh_.resolveName(rule.input).c_str(),
             nh_.resolveName(rule.output).c_str(), rule.delay_s);
  }
  timer_ = nh_.createSteadyTimer(ros::WallDuration(1.0 / config.poll_rate_hz),
                                 [this](const ros::SteadyTimerEvent&) { onTimer(); });
}

double DelayRelayNode::nowS()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void DelayRelayNode::onMessage(Channel& channel, const RawMessageConstPtr& message)
{
  if (channel.rule.delay_s == 0.0)
  {
    publish(channel, message);
    return;
  }
  channel.queue.push(nowS(), message);
  if (channel.queue.dropped() != channel.reported_drops)
  {
    channel.reported_drops = channel.queue.dropped();
    ROS_WARN_THROTTLE(5.0, "delay_relay: %s queue full, %zu messages dropped so far (raise ~max_queue)",
                      channel.rule.input.c_str(), channel.reported_drops);
  }
}

void DelayRelayNode::publish(Channel& channel, const RawMessageConstPtr& message)
{
  if (channel.datatype.empty())
  {
    ros::AdvertiseOptions options(channel.rule.output, 100, message->md5sum, message->datatype, message->definition);
    options.latch = message->latching;
    channel.publisher = nh_.advertise(options);
    channel.datatype = message->datatype;
    channel.advertised_at = ros::WallTime::now();
    // The output only exists from now on: subscribers still have to connect, and whatever is
    // published before they do is lost (a goal, a confirmation). Hold it until they are connected.
    channel.connecting = true;
  }
  else if (message->datatype != channel.datatype)
  {
    ++channel.type_mismatches;
    ROS_WARN_THROTTLE(5.0, "delay_relay: %s carried %s after %s; %lu such messages dropped", channel.rule.input.c_str(),
                      message->datatype.c_str(), channel.datatype.c_str(),
                      static_cast<unsigned long>(channel.type_mismatches));
    return;
  }
  if (channel.connecting)
  {
    channel.held.push_back(message);
    return;
  }
  channel.publisher.publish(*message);
  ++channel.relayed;
}

bool DelayRelayNode::connected(Channel& channel) const
{
  if ((ros::WallTime::now() - channel.advertised_at).toSec() > connect_timeout_s_)
    return true;
  XmlRpc::XmlRpcValue args;
  XmlRpc::XmlRpcValue result;
  XmlRpc::XmlRpcValue payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, false) || payload.size() < 2)
    return false;
  const std::string topic = channel.publisher.getTopic();
  int expected = 0;
  XmlRpc::XmlRpcValue& subscribers = payload[1];
  for (int i = 0; i < subscribers.size(); ++i)
    if (static_cast<std::string>(subscribers[i][0]) == topic)
      for (int j = 0; j < subscribers[i][1].size(); ++j)
        if (static_cast<std::string>(subscribers[i][1][j]) != ros::this_node::getName())
          ++expected;
  return static_cast<int>(channel.publisher.getNumSubscribers()) >= expected;
}

void DelayRelayNode::onTimer()
{
  const double now_s = nowS();
  for (auto& channel : channels_)
  {
    for (const auto& message : channel->queue.popDue(now_s))
      publish(*channel, message);
    if (channel->connecting && connected(*channel))
    {
      channel->connecting = false;
      for (const auto& message : channel->held)
      {
        channel->publisher.publish(*message);
        ++channel->relayed;
      }
      channel->held.clear();
    }
  }
}
}  // namespace rover_turn_assist::nodes
