#include "tcva/schema/yaml_archive.h"

#include <gtest/gtest.h>

namespace tcva::schema {
namespace {

enum class Tyre { knobbly, slick, all_season };
inline constexpr EnumName<Tyre> kTyreNames[] = {{Tyre::knobbly, "knobbly"}, {Tyre::slick, "slick"}, {Tyre::all_season, "all_season"}};
constexpr const auto& enum_names(Tyre) { return kTyreNames; }

struct Wheel {
  double radius = 0.1;
  Tyre kind = Tyre::knobbly;
  template <class V>
  void visit(V& v) {
    v("radius", radius, "wheel radius [m]", Spec().above(0).max(2));
    v("kind", kind, "tyre");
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
  std::optional<Wheel> roof_rack;    // an optional section: absent unless given
  std::string colour = "red";        // an open set would stay a string with its choices
  std::vector<Tyre> allowed{Tyre::knobbly};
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
    v("roof_rack", roof_rack, "a wheel on the roof");
    v("colour", colour, "paint", Spec().one_of({"red", "blue"}));
    v("allowed", allowed, "tyres it may wear");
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
  EXPECT_EQ(c.front.kind, Tyre::knobbly);
  ASSERT_EQ(c.spares.size(), 2u);
  EXPECT_EQ(c.spares[0].kind, Tyre::slick);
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

// a key written twice would be half ignored (a lookup finds the first): both lines are named
TEST(YamlArchive, AKeyGivenTwiceIsAnErrorNamingBothLines) {
  EXPECT_EQ(error_of("name: a\nmass: 3\nname: b\n"), "car.yaml:3:1: name: given twice, at line 1 and line 3");
  EXPECT_EQ(error_of("name: a\nspares:\n  - {kind: slick, radius: 0.2, kind: slick}\n"),
            "car.yaml:3:32: spares[0].kind: given twice on line 3, at columns 6 and 32");
  EXPECT_EQ(error_of("name: a\nfront:\n  radius: 0.2\n  radius: 0.3\n"), "car.yaml:4:3: front.radius: given twice, at line 3 and line 4");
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
  EXPECT_EQ(c.front.kind, Tyre::slick);
  EXPECT_DOUBLE_EQ(c.spares[1].radius, 0.25);
  EXPECT_EQ(c.gears, std::vector<double>{9});
  // an override is checked like the file
  EXPECT_NE(error_of("name: a\n", {"front.radius=9"}).find("front.radius: value 9"), std::string::npos);
  EXPECT_NE(error_of("name: a\n", {"frnt.radius=1"}).find("did you mean 'front'"), std::string::npos);
  EXPECT_NE(error_of("name: a\nspares: []\n", {"spares.3.radius=1"}).find("not an index"), std::string::npos);
  EXPECT_NE(error_of("name: a\n", {"mass"}).find("expected KEY=VALUE"), std::string::npos);
}

// an enum field reads and writes its names; an unknown name fails with the
// file, line, column, key and every accepted name, like a string's choices
TEST(YamlArchive, EnumFieldsReadWriteAndRefuseUnknownNames) {
  Car c = load("name: a\nfront: {kind: all_season}\nallowed: [slick, knobbly]\n");
  EXPECT_EQ(c.front.kind, Tyre::all_season);
  EXPECT_EQ(c.allowed, (std::vector<Tyre>{Tyre::slick, Tyre::knobbly}));
  const std::string text = to_yaml_string(c);
  EXPECT_NE(text.find("kind: all_season\n"), std::string::npos) << text;
  EXPECT_NE(text.find("allowed: [slick, knobbly]"), std::string::npos) << text;
  EXPECT_EQ(load(text).front.kind, Tyre::all_season);

  const std::string e = error_of("name: a\nfront:\n  kind: slik\n");
  EXPECT_NE(e.find("car.yaml:3:9: front.kind: 'slik' is not one of knobbly|slick|all_season (did you mean 'slick'?)"),
            std::string::npos) << e;
  const std::string in_list = error_of("name: a\nallowed: [slick, winter]\n");
  EXPECT_NE(in_list.find("car.yaml:2:18: allowed[1]: 'winter' is not one of knobbly|slick|all_season"), std::string::npos)
      << in_list;
  EXPECT_NE(error_of("name: a\nfront: {kind: [slick]}\n").find("front.kind: expected a string"), std::string::npos);
  EXPECT_NE(error_of("name: a\n", {"front.kind=2"}).find("front.kind: '2' is not one of"), std::string::npos);

  EXPECT_EQ(name_of(Tyre::all_season), "all_season");
  EXPECT_EQ(enum_choices<Tyre>(), (std::vector<std::string>{"knobbly", "slick", "all_season"}));
  EXPECT_EQ(enum_value<Tyre>("slick"), Tyre::slick);
  EXPECT_THROW(enum_value<Tyre>("winter"), std::logic_error);
  EXPECT_THROW(name_of(static_cast<Tyre>(7)), std::logic_error);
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
  EXPECT_EQ(find("front.kind")->type, "string");
  EXPECT_EQ(find("front.kind")->value, "knobbly");
  EXPECT_EQ(find("front.kind")->accepts, "one of knobbly|slick|all_season");
  EXPECT_EQ(find("allowed")->accepts, "one of knobbly|slick|all_season");
  EXPECT_EQ(find("colour")->accepts, "one of red|blue");
  ASSERT_TRUE(find("spares[].radius"));
  EXPECT_EQ(find("mass")->doc, "[kg]");
  // an optional section's keys, with the defaults they take when it is given
  ASSERT_TRUE(find("roof_rack"));
  EXPECT_EQ(find("roof_rack")->type, "optional section");
  ASSERT_TRUE(find("roof_rack.kind"));
  EXPECT_EQ(find("roof_rack.kind")->accepts, "one of knobbly|slick|all_season");
}

}  // namespace
}  // namespace tcva::schema
