#include <gtest/gtest.h>
#include <sensor_msgs/point_cloud2_iterator.h>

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

TEST(ElevationConversion, FilterSpecsRoundTripThroughXmlRpc)
{
  XmlRpc::XmlRpcValue list;
  list[0] = filter("fill", "median_fill");
  list[0]["params"] = params();
  list[1] = filter("smooth", "variance_weighted_convolution");
  const std::vector<elevation::FilterSpec> specs = ros_io::toFilterSpecs(list);
  const std::vector<elevation::FilterSpec> again = ros_io::toFilterSpecs(ros_io::toXmlRpc(specs));
  ASSERT_EQ(again.size(), specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i)
  {
    EXPECT_EQ(again[i].name, specs[i].name);
    EXPECT_EQ(again[i].type, specs[i].type);
    EXPECT_EQ(again[i].params.values(), specs[i].params.values());
  }
  EXPECT_EQ(ros_io::toXmlRpc(elevation::ParamMap::Value(7L)).getType(), XmlRpc::XmlRpcValue::TypeInt);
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

namespace
{
/// 3 x 3 cells of 0.1 m, heights 0 .. 0.8 m by cell index, the centre cell unknown.
elevation::ElevationMap bumpyMap()
{
  elevation::GridGeometry g;
  g.resolution_m = 0.1;
  g.width = 3;
  g.height = 3;
  elevation::ElevationMap map(g);
  map.frame_id = "odom";
  auto& h = map.add("filtered");
  for (std::size_t i = 0; i < h.size(); ++i)
    h[i] = 0.1f * static_cast<float>(i);
  h[4] = NAN;
  return map;
}
}  // namespace

TEST(ElevationConversion, CloudHasOnePointPerKnownCellAtItsCentre)
{
  const sensor_msgs::PointCloud2 c = ros_io::toCloud(bumpyMap(), "filtered", ros::Time(3, 0));
  EXPECT_EQ(c.header.frame_id, "odom");
  EXPECT_EQ(c.width * c.height, 8u);
  ASSERT_EQ(c.fields.size(), 4u);
  EXPECT_EQ(c.fields[3].name, "rgb");
  sensor_msgs::PointCloud2ConstIterator<float> x(c, "x"), y(c, "y"), z(c, "z");
  sensor_msgs::PointCloud2ConstIterator<std::uint8_t> rgb(c, "rgb");
  // First point: cell (0, 0), the lowest: blue end of the colour map.
  EXPECT_NEAR(*x, 0.05f, 1e-6);
  EXPECT_NEAR(*y, 0.05f, 1e-6);
  EXPECT_EQ(*z, 0.0f);
  EXPECT_GT(rgb[0], rgb[2]);  // b above r
  // Fifth point: cell (2, 1) (the unknown centre is skipped).
  x += 4;
  y += 4;
  z += 4;
  EXPECT_NEAR(*x, 0.25f, 1e-6);
  EXPECT_NEAR(*y, 0.15f, 1e-6);
  EXPECT_NEAR(*z, 0.5f, 1e-6);
}

TEST(ElevationConversion, MeshHasTwoTrianglesPerQuadOfKnownCorners)
{
  elevation::ElevationMap map = bumpyMap();
  // Stride 1: every quad of 2 x 2 cells touches the unknown centre, so none is drawn.
  EXPECT_TRUE(ros_io::toMesh(map, "filtered", 1, ros::Time(0)).points.empty());
  // Stride 2: one quad over the four corner cells.
  const visualization_msgs::Marker m = ros_io::toMesh(map, "filtered", 2, ros::Time(0));
  EXPECT_EQ(m.type, visualization_msgs::Marker::TRIANGLE_LIST);
  EXPECT_EQ(m.header.frame_id, "odom");
  ASSERT_EQ(m.points.size(), 6u);
  ASSERT_EQ(m.colors.size(), 6u);
  EXPECT_NEAR(m.points[2].x, 0.25, 1e-9);  // third vertex: cell (2, 2)
  EXPECT_NEAR(m.points[2].y, 0.25, 1e-9);
  EXPECT_NEAR(m.points[2].z, 0.8, 1e-6);
  EXPECT_GT(m.colors[2].r, m.colors[2].b);  // the highest: red end
  map.layer("filtered")[4] = 0.4f;
  EXPECT_EQ(ros_io::toMesh(map, "filtered", 1, ros::Time(0)).points.size(), 4u * 6u);
}
