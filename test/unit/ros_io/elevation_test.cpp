#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/ros_io/elevation.h"
#include "expect_error.h"

using namespace rover_turn_assist;

namespace
{
XmlRpc::XmlRpcValue params()
{
  XmlRpc::XmlRpcValue p;
  p["radius_m"] = 0.1;
  p["cells"] = 5;
  p["enabled"] = true;
  p["mode"] = std::string("median");
  return p;
}

XmlRpc::XmlRpcValue filter(const std::string& name, const std::string& type)
{
  XmlRpc::XmlRpcValue f;
  f["name"] = name;
  f["type"] = type;
  return f;
}

void expectConfigError(const XmlRpc::XmlRpcValue& list, const std::string& part)
{
  expectErrorWith<ConfigError>([&] { ros_io::toFilterSpecs(list); }, part);
}
}  // namespace

TEST(ElevationConversion, ScalarsBecomeTypedParameters)
{
  const elevation::ParamMap p = ros_io::toParamMap(params(), "filter 'fill'");
  EXPECT_EQ(p.context(), "filter 'fill'");
  ASSERT_EQ(p.values().size(), 4u);
  EXPECT_EQ(std::get<double>(p.values().at("radius_m")), 0.1);
  EXPECT_EQ(std::get<long>(p.values().at("cells")), 5);
  EXPECT_EQ(std::get<bool>(p.values().at("enabled")), true);
  EXPECT_EQ(std::get<std::string>(p.values().at("mode")), "median");
}

TEST(ElevationConversion, NonScalarsAndNonMapsAreRefusedNamingTheKey)
{
  XmlRpc::XmlRpcValue p = params();
  p["nested"][0] = 1;
  expectErrorWith<ConfigError>([&] { ros_io::toParamMap(p, "elevation_mapper"); },
                               "elevation_mapper: parameter 'nested' must be a scalar");
  EXPECT_THROW(ros_io::toParamMap(XmlRpc::XmlRpcValue(3), "x"), ConfigError);
}

TEST(ElevationConversion, FilterListInOrderWithTheirParameters)
{
  XmlRpc::XmlRpcValue list;
  list[0] = filter("fill", "median_fill");
  list[0]["params"] = params();
  list[1] = filter("smooth", "variance_weighted_convolution");
  const std::vector<elevation::FilterSpec> specs = ros_io::toFilterSpecs(list);
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].name, "fill");
  EXPECT_EQ(specs[0].type, "median_fill");
  EXPECT_EQ(specs[0].params.context(), "filter 'fill'");
  EXPECT_EQ(specs[0].params.values().size(), 4u);
  EXPECT_EQ(specs[1].name, "smooth");
  EXPECT_TRUE(specs[1].params.values().empty());
}

TEST(ElevationConversion, MalformedFilterListsAreRefusedNamingTheEntry)
{
  expectConfigError(XmlRpc::XmlRpcValue(std::string("fill")), "must be a list");
  XmlRpc::XmlRpcValue list;
  list[0] = filter("fill", "median_fill");
  list[1] = 4;
  expectConfigError(list, "elevation_filters[1] must be a map");
  list[1] = filter("smooth", "x");
  list[1]["parameters"] = params();
  expectConfigError(list, "elevation_filters[1]: unknown key 'parameters'");
  list[1] = filter("smooth", "x");
  list[1]["type"] = 3;
  expectConfigError(list, "elevation_filters[1] needs string name and type");
  XmlRpc::XmlRpcValue no_name;
  no_name[0]["type"] = std::string("median_fill");
  expectConfigError(no_name, "elevation_filters[0] needs string name and type");
  list[1] = filter("smooth", "x");
  list[1]["params"] = 0.5;
  expectConfigError(list, "filter 'smooth': expected a map of parameters");
}

TEST(ElevationConversion, MapMessageHasTheGeometryAndTheLayersAsked)
{
  elevation::GridGeometry g;
  g.resolution_m = 0.01;
  g.width = 3;
  g.height = 2;
  g.origin_x_m = -0.5;
  g.origin_y_m = 1.0;
  elevation::ElevationMap map(g);
  map.frame_id = "map";
  map.add("mean", 0.25f);
  map.add("variance", 1e-4f);
  map.add("count", 2.0f);

  const ros::Time stamp(5, 0);
  const auto all = ros_io::toMsg(map, {}, stamp);
  EXPECT_EQ(all.header.frame_id, "map");
  EXPECT_EQ(all.header.stamp, stamp);
  EXPECT_EQ(all.resolution_m, 0.01);
  EXPECT_EQ(all.width, 3u);
  EXPECT_EQ(all.height, 2u);
  EXPECT_EQ(all.origin.position.x, -0.5);
  EXPECT_EQ(all.origin.position.y, 1.0);
  EXPECT_EQ(all.origin.orientation.w, 1.0);
  EXPECT_EQ(all.layers.size(), 3u);

  // Asked order; a layer the map does not have (yet) is left out.
  const auto some = ros_io::toMsg(map, {"count", "filtered", "mean"}, stamp);
  ASSERT_EQ(some.layers.size(), 2u);
  EXPECT_EQ(some.layers[0].name, "count");
  EXPECT_EQ(some.layers[1].name, "mean");
  ASSERT_EQ(some.layers[1].data.size(), 6u);
  EXPECT_EQ(some.layers[1].data[5], 0.25f);
}
