#include "tcva/schema/yaml_archive.h"

#include <gtest/gtest.h>

namespace tcva::schema {
namespace {

struct Wheel {
  double radius = 0.1;
  std::string kind = "knobbly";
  template <class V>
  void visit(V& v) {
    v("radius", radius, "wheel radius [m]", Spec().above(0).max(2));
    v("kind", kind, "tyre", Spec().one_of({"knobbly", "slick"}));
  }
};

struct Car {
  std::string name;
  int wheels = 4;
  double mass = 10;
  bool lights = false;
  std::vector<double> gears{1, 2};
  Wheel front;
  std::vector<Wheel> spares;
  std::optional<double> top_speed;
  template <class V>
  void visit(V& v) {
    v("name", name, "what it is called", Spec().required());
    v("wheels", wheels, "count", Spec().range(3, 8));
    v("mass", mass, "[kg]", Spec().above(0));
    v("lights", lights, "headlights");
    v("gears", gears, "ratios", Spec().above(0));
    v("front", front, "front wheels");
    v("spares", spares, "spare wheels");
    v("top_speed", top_speed, "optional [m/s]", Spec().above(0));
  }
};

Car load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  YAML::Node root = parse_string(text, "car.yaml");
  for (const auto& o : overrides) apply_override(root, o);
  return load_node<Car>(root, "car.yaml");
}

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load(text, overrides);
  } catch (const ConfigError& e) {
    // a config error is bad input: the command exits 2
    EXPECT_EQ(e.exit_code(), kExitBadInput);
    return e.what();
  }
  return "no error";
}

TEST(YamlArchive, ReadsEveryKindOfFieldAndKeepsDefaults) {
  Car c = load("name: buggy\nmass: 12.5\nlights: true\ngears: [3, 4, 5]\nfront: {radius: 0.2}\n"
               "spares:\n  - {kind: slick}\n  - {radius: 0.3}\ntop_speed: 7\n");
  EXPECT_EQ(c.name, "buggy");
  EXPECT_EQ(c.wheels, 4);
  EXPECT_DOUBLE_EQ(c.mass, 12.5);
  EXPECT_TRUE(c.lights);
  EXPECT_EQ(c.gears, (std::vector<double>{3, 4, 5}));
  EXPECT_DOUBLE_EQ(c.front.radius, 0.2);
  EXPECT_EQ(c.front.kind, "knobbly");
  ASSERT_EQ(c.spares.size(), 2u);
  EXPECT_EQ(c.spares[0].kind, "slick");
  EXPECT_DOUBLE_EQ(c.spares[1].radius, 0.3);
  ASSERT_TRUE(c.top_speed);
  EXPECT_DOUBLE_EQ(*c.top_speed, 7);
}

TEST(YamlArchive, UnknownKeyNamesFileLineAndNearestKey) {
  std::string e = error_of("name: buggy\nfront:\n  radius: 0.2\n  kidn: slick\n");
  EXPECT_NE(e.find("car.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("front.kidn"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'kind'"), std::string::npos) << e;
}

TEST(YamlArchive, WrongTypeOutOfRangeChoicesAndRequiredAreErrors) {
  EXPECT_NE(error_of("name: a\nmass: heavy\n").find("car.yaml:2:7: mass: expected a finite number, got 'heavy'"),
            std::string::npos);
  EXPECT_NE(error_of("name: a\nwheels: 2.5\n").find("wheels: expected an integer"), std::string::npos);
  EXPECT_NE(error_of("name: a\nwheels: 9\n").find("wheels: value 9 is outside [3, 8]"), std::string::npos);
  EXPECT_NE(error_of("name: a\nmass: 0\n").find("mass: value 0 is outside (0, inf)"), std::string::npos);
  EXPECT_NE(error_of("name: a\nfront: {kind: slik}\n").find("did you mean 'slick'"), std::string::npos);
  EXPECT_NE(error_of("mass: 3\n").find("name: missing required key"), std::string::npos);
  EXPECT_NE(error_of("name: a\ngears: 3\n").find("gears: expected a list"), std::string::npos);
  EXPECT_NE(error_of("name: a\nspares: [{radius: -1}]\n").find("spares[0].radius"), std::string::npos);
  EXPECT_NE(error_of("name: a\nlights: maybe\n").find("lights: expected true or false"), std::string::npos);
  EXPECT_NE(error_of("name: [a\n").find("car.yaml:"), std::string::npos);
}

TEST(YamlArchive, OverridesSetNestedKeysAndListItems) {
  Car c = load("name: a\nspares: [{radius: 0.1}, {radius: 0.2}]\n",
               {"mass=20", "front.kind=slick", "spares.1.radius=0.25", "gears=[9]"});
  EXPECT_DOUBLE_EQ(c.mass, 20);
  EXPECT_EQ(c.front.kind, "slick");
  EXPECT_DOUBLE_EQ(c.spares[1].radius, 0.25);
  EXPECT_EQ(c.gears, std::vector<double>{9});
  // an override is checked like the file
  EXPECT_NE(error_of("name: a\n", {"front.radius=9"}).find("front.radius: value 9"), std::string::npos);
  EXPECT_NE(error_of("name: a\n", {"frnt.radius=1"}).find("did you mean 'front'"), std::string::npos);
  EXPECT_NE(error_of("name: a\nspares: []\n", {"spares.3.radius=1"}).find("not an index"), std::string::npos);
  EXPECT_NE(error_of("name: a\n", {"mass"}).find("expected KEY=VALUE"), std::string::npos);
}

TEST(YamlArchive, DumpedYamlLoadsBackToTheSameValues) {
  Car c = load("name: buggy\nmass: 0.1\ngears: [0.3333333333333333, 2]\nspares: [{kind: slick}]\n");
  std::string text = to_yaml_string(c);
  Car d = load(text);
  EXPECT_EQ(to_yaml_string(d), text);
  EXPECT_DOUBLE_EQ(d.gears[0], c.gears[0]);
  EXPECT_NE(text.find("mass: 0.1\n"), std::string::npos) << text;
}

TEST(YamlArchive, ExplainListsEveryKeyWithTypeDefaultAndRange) {
  auto rows = explain(Car{});
  auto find = [&](const std::string& key) -> const FieldDoc* {
    for (const auto& r : rows)
      if (r.key == key) return &r;
    return nullptr;
  };
  ASSERT_TRUE(find("wheels"));
  EXPECT_EQ(find("wheels")->type, "int");
  EXPECT_EQ(find("wheels")->value, "4");
  EXPECT_EQ(find("wheels")->accepts, "[3, 8]");
  ASSERT_TRUE(find("front.kind"));
  EXPECT_EQ(find("front.kind")->accepts, "one of knobbly|slick");
  ASSERT_TRUE(find("spares[].radius"));
  EXPECT_EQ(find("mass")->doc, "[kg]");
}

}  // namespace
}  // namespace tcva::schema
