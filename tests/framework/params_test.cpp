// Typed parameters: defaults recorded, unknown keys rejected naming the component and the keys
// it accepts, wrong types and out-of-range values rejected with their source and the range in
// words, registered per-name defaults, nested component keys, and --set parsing.
#include "mapfbench/params.hpp"

#include <gtest/gtest.h>

#include "apps/commands/command.hpp"
#include "mapfbench/error.hpp"

namespace mapfbench {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Params, DefaultsAreReturnedAndRecorded) {
  Params p;
  EXPECT_EQ(p.get<int>("max_steps", 100, "step limit"), 100);
  EXPECT_EQ(p.get<double>("ratio", 0.5, "a ratio"), 0.5);
  EXPECT_EQ(p.get<std::string>("mode", "fast", "a mode"), "fast");
  EXPECT_TRUE(p.get<bool>("swap", true, "swap on"));
  p.finish();
  EXPECT_EQ(p.resolved().dump(), R"({"max_steps":100,"ratio":0.5,"mode":"fast","swap":true})");
  ASSERT_EQ(p.specs().size(), 4u);
  EXPECT_EQ(p.specs()[0].key, "max_steps");
  EXPECT_EQ(p.specs()[0].type, "int");
  EXPECT_EQ(p.specs()[0].default_value, "100");
  EXPECT_EQ(p.specs()[0].doc, "step limit");
  EXPECT_EQ(p.specs()[1].type, "float");
  EXPECT_EQ(p.specs()[3].type, "bool");
  EXPECT_EQ(p.specs()[3].default_value, "true");
}

TEST(Params, ValuesFromYamlAndSetOverride) {
  Params p = Params::from_yaml(YAML::Load("{max_steps: 5, mode: slow}"), "planner 'x'", "c.yaml");
  p.set("max_steps", "7");
  EXPECT_EQ(p.get<int>("max_steps", 100, ""), 7);
  EXPECT_EQ(p.get<std::string>("mode", "fast", ""), "slow");
  p.finish();
  EXPECT_EQ(p.resolved()["max_steps"], 7);
}

TEST(Params, UnknownKeyNamesComponentAndAcceptedKeys) {
  Params p =
      Params::from_yaml(YAML::Load("{max_steps: 5, max_step: 6}"), "planner 'pibt'", "c.yaml");
  p.get<int>("max_steps", 100, "");
  p.get<int>("seed_offset", 0, "");
  EXPECT_EQ(error_of([&] { p.finish(); }),
            "c.yaml:1: planner 'pibt': unknown parameter 'max_step'; accepted: max_steps, "
            "seed_offset");
}

TEST(Params, UnknownSetKeyWithNoParameters) {
  Params p = Params::from_yaml(YAML::Node(), "planner 'test'");
  p.set("bogus", "1", "--set bogus");
  EXPECT_EQ(error_of([&] { p.finish(); }),
            "--set bogus: planner 'test': unknown parameter 'bogus'; accepted: (none)");
}

TEST(Params, WrongTypes) {
  Params p = Params::from_yaml(YAML::Node(), "planner 'x'");
  p.set("a", "abc");
  p.set("b", "3.5");
  p.set("c", "[1, 2]");
  p.set("d", "maybe");
  p.set("e", "99999999999");
  p.set("f", "1.5e3");
  p.set("g", "[1, 2]");
  EXPECT_EQ(error_of([&] { p.get<int>("a", 0, ""); }),
            "--set: planner 'x': parameter 'a' expects an int, got 'abc'");
  EXPECT_EQ(error_of([&] { p.get<int>("b", 0, ""); }),
            "--set: planner 'x': parameter 'b' expects an int, got '3.5'");
  EXPECT_EQ(error_of([&] { p.get<double>("c", 0, ""); }),
            "--set: planner 'x': parameter 'c' expects a float, got a list");
  EXPECT_EQ(error_of([&] { p.get<bool>("d", false, ""); }),
            "--set: planner 'x': parameter 'd' expects a bool, got 'maybe'");
  EXPECT_EQ(error_of([&] { p.get<int>("e", 0, ""); }),
            "--set: planner 'x': parameter 'e' expects an int <= 2147483647, got 99999999999");
  EXPECT_DOUBLE_EQ(p.get<double>("f", 0, ""), 1500.0);
  EXPECT_EQ(error_of([&] { p.get<int>("g", 1, "", at_least(1)); }),
            "--set: planner 'x': parameter 'g' expects an int >= 1, got a list");
}

TEST(Params, WrongTypeFromYamlNamesItsLine) {
  Params p = Params::from_yaml(YAML::Load("a: 1\nb: [x]\n"), "planner 'x'", "c.yaml");
  EXPECT_EQ(error_of([&] { p.get<int>("b", 0, ""); }),
            "c.yaml:2: planner 'x': parameter 'b' expects an int, got a list");
}

TEST(ParamRange, SaysItsBoundsInWords) {
  EXPECT_EQ(at_least(1).bounds(), ">= 1");
  EXPECT_EQ(at_most(-2).bounds(), "<= -2");
  EXPECT_EQ(greater_than(0.0).bounds(), "> 0");
  EXPECT_EQ(less_than(2.5).bounds(), "< 2.5");
  EXPECT_EQ(in_range(0.0, 1.0).bounds(), "in [0, 1]");
  EXPECT_EQ(in_half_open_range(0.0, 1.0).bounds(), "in [0, 1)");
  EXPECT_EQ(ParamRange<int>{}.bounds(), "");
  EXPECT_EQ(at_least(1).expects(), "an int >= 1");
  EXPECT_EQ(in_range(0.001, 0.5).expects(), "a float in [0.001, 0.5]");
  // An int literal serves a wider or a float parameter.
  const ParamRange<double> d = at_least(1);
  EXPECT_EQ(d.expects(), "a float >= 1");
  EXPECT_FALSE(d.contains(0.5));
  EXPECT_TRUE(d.contains(1.0));
  const ParamRange<uint64_t> u = in_range(1, 5);
  EXPECT_TRUE(u.contains(5));
  EXPECT_FALSE(u.contains(6));
}

TEST(ParamRange, EndsAreIncludedOrExcludedAsDeclared) {
  EXPECT_TRUE(in_range(0, 3).contains(0));
  EXPECT_TRUE(in_range(0, 3).contains(3));
  EXPECT_FALSE(in_range(0, 3).contains(4));
  EXPECT_FALSE(greater_than(0.0).contains(0.0));
  EXPECT_TRUE(greater_than(0.0).contains(1e-300));
  EXPECT_TRUE(in_half_open_range(0.0, 1.0).contains(0.0));
  EXPECT_FALSE(in_half_open_range(0.0, 1.0).contains(1.0));
  EXPECT_FALSE(ParamRange<double>{}.contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(ParamRange<double>{}.contains(std::numeric_limits<double>::quiet_NaN()));
}

TEST(Params, RangeErrorsNameComponentKeyRangeAndSource) {
  Params p = Params::from_yaml(YAML::Load("horizon: 10\nmax_steps: 0\nratio: 1.5\n"),
                               "planner 'fhhf'", "c.yaml");
  p.set("horizon", "-3", "--set horizon");
  EXPECT_EQ(error_of([&] { p.get<int>("horizon", 10, "", at_least(1)); }),
            "--set horizon: planner 'fhhf': parameter 'horizon' expects an int >= 1, got -3");
  EXPECT_EQ(error_of([&] { p.get<int>("max_steps", 100, "", at_least(1)); }),
            "c.yaml:2: planner 'fhhf': parameter 'max_steps' expects an int >= 1, got 0");
  EXPECT_EQ(error_of([&] { p.get<double>("ratio", 0.5, "", in_range(0.0, 1.0)); }),
            "c.yaml:3: planner 'fhhf': parameter 'ratio' expects a float in [0, 1], got 1.5");
}

TEST(Params, NegativeIntsWhereTheRangeAllowsThem) {
  Params p = Params::from_yaml(YAML::Load("{radius: -1, offset: -9223372036854775808}"),
                               "planner 'fhhf'", "c.yaml");
  p.set("grouper.radius", "-1", "--set grouper.radius");
  p.set("low", "-2147483648");
  EXPECT_EQ(p.get<int>("radius", 2, "", at_least(-1)), -1);
  EXPECT_EQ(p.child("grouper").get<int>("radius", -1, "", at_least(-1)), -1);
  EXPECT_EQ(p.get<int64_t>("offset", 0, ""), std::numeric_limits<int64_t>::min());
  EXPECT_EQ(p.get<int>("low", 0, ""), std::numeric_limits<int>::min());
  p.finish();
  EXPECT_EQ(p.resolved()["radius"], -1);
}

TEST(Params, HugeIntsAreOutOfRangeNeverTruncated) {
  Params p = Params::from_yaml(YAML::Node(), "planner 'x'");
  p.set("a", "4294967296");
  p.set("b", "-2147483649");
  p.set("c", "9223372036854775808");
  p.set("d", "18446744073709551615");
  p.set("e", "18446744073709551616");
  p.set("f", "-1");
  p.set("g", "-99999999999999999999999");
  EXPECT_EQ(error_of([&] { p.get<int>("a", 1, "", at_least(1)); }),
            "--set: planner 'x': parameter 'a' expects an int in [1, 2147483647], got 4294967296");
  EXPECT_EQ(error_of([&] { p.get<int>("b", 0, ""); }),
            "--set: planner 'x': parameter 'b' expects an int >= -2147483648, got -2147483649");
  EXPECT_EQ(error_of([&] { p.get<int64_t>("c", 0, ""); }),
            "--set: planner 'x': parameter 'c' expects an int <= 9223372036854775807, got "
            "9223372036854775808");
  EXPECT_EQ(p.get<uint64_t>("d", 0, ""), std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(error_of([&] { p.get<uint64_t>("e", 0, ""); }),
            "--set: planner 'x': parameter 'e' expects an int <= 18446744073709551615, got "
            "18446744073709551616");
  EXPECT_EQ(error_of([&] { p.get<uint64_t>("f", 0, ""); }),
            "--set: planner 'x': parameter 'f' expects an int >= 0, got -1");
  EXPECT_EQ(error_of([&] { p.get<int64_t>("g", 0, "", at_most(5)); }),
            "--set: planner 'x': parameter 'g' expects an int in [-9223372036854775808, 5], got "
            "-99999999999999999999999");
}

TEST(Params, IntsInYamlsForms) {
  Params p;
  p.set("hex", "0x1F");
  p.set("oct", "0o17");
  p.set("plus", "+7");
  p.set("zero", "-0");
  p.set("float", "3.0");
  EXPECT_EQ(p.get<int>("hex", 0, ""), 31);
  EXPECT_EQ(p.get<int>("oct", 0, ""), 15);
  EXPECT_EQ(p.get<int>("plus", 0, ""), 7);
  EXPECT_EQ(p.get<int>("zero", 1, "", at_least(0)), 0);
  EXPECT_EQ(error_of([&] { p.get<int>("float", 0, ""); }),
            "--set: parameters: parameter 'float' expects an int, got '3.0'");
}

TEST(Params, FloatsMustBeFiniteAndInRange) {
  Params p = Params::from_yaml(YAML::Node(), "planner 'x'");
  for (const char* v : {".inf", "-.inf", ".nan", "nan", "inf", "1e999"}) {
    p.set("v", v);
    EXPECT_EQ(error_of([&] { p.get<double>("v", 0, ""); }),
              std::string("--set: planner 'x': parameter 'v' expects a finite float, got ") + v);
  }
  p.set("v", ".inf");
  EXPECT_EQ(error_of([&] { p.get<double>("v", 1, "", at_least(1.0)); }),
            "--set: planner 'x': parameter 'v' expects a finite float >= 1, got .inf");
  p.set("v", "0");
  EXPECT_EQ(error_of([&] { p.get<double>("v", 1, "", greater_than(0.0)); }),
            "--set: planner 'x': parameter 'v' expects a float > 0, got 0");
  p.set("v", "1e-999");  // underflows to zero: a number, not an error
  EXPECT_EQ(p.get<double>("v", 1, "", at_least(0.0)), 0.0);
  p.set("v", "+.5");
  EXPECT_EQ(p.get<double>("v", 1, "", in_range(0.0, 1.0)), 0.5);
  p.set("v", "1.0");
  EXPECT_EQ(p.get<double>("v", 0, "", in_range(0.0, 1.0)), 1.0);
  p.set("v", "0.5x");
  EXPECT_EQ(error_of([&] { p.get<double>("v", 0, "", in_range(0.0, 1.0)); }),
            "--set: planner 'x': parameter 'v' expects a float in [0, 1], got '0.5x'");
}

TEST(Params, RangeIsRecordedInTheSpec) {
  Params p;
  p.get<int>("horizon", 10, "planning horizon", at_least(1));
  p.get<double>("prob", 0.1, "a probability", in_range(0.0, 1.0));
  p.get<int>("free", 3, "any int");
  ASSERT_EQ(p.specs().size(), 3u);
  EXPECT_EQ(p.specs()[0].range, ">= 1");
  EXPECT_EQ(p.specs()[1].range, "in [0, 1]");
  EXPECT_EQ(p.specs()[2].range, "");
}

TEST(Params, DefaultOutsideItsOwnRangeIsReported) {
  Params p = Params::from_yaml(YAML::Node(), "planner 'x'");
  EXPECT_EQ(error_of([&] { p.get<int>("n", 0, "", at_least(1)); }),
            "planner 'x': the default of parameter 'n' (0) is outside its declared range (>= 1)");
}

TEST(Params, RegisteredDefaultsReplaceTheCodesDefaults) {
  Params p = Params::from_yaml(YAML::Load("{b: 7}"), "planner 'x'", "c.yaml");
  p.set_defaults({{"a", "5"}, {"b", "6"}, {"mode", "slow"}, {"congestion", "enlarge"}},
                 "defaults of 'x2'");
  p.set_defaults({{"a", "9"}, {"congestion.radius", "4"}}, "defaults of the component");
  EXPECT_EQ(p.get<int>("a", 1, "", at_least(1)), 5);  // the first registered default wins
  EXPECT_EQ(p.get<int>("b", 1, ""), 7);               // a given value beats every default
  EXPECT_EQ(p.get<std::string>("mode", "fast", ""), "slow");
  EXPECT_EQ(p.component("congestion", "none", ""), "enlarge");
  EXPECT_EQ(p.child("congestion").get<int>("radius", 2, ""), 4);
  EXPECT_TRUE(p.unused_defaults().empty());
  p.finish();
  ASSERT_EQ(p.specs().size(), 5u);
  EXPECT_EQ(p.specs()[0].default_value, "5");
  EXPECT_EQ(p.specs()[1].default_value, "6");
  EXPECT_EQ(p.specs()[2].default_value, "slow");
  EXPECT_EQ(p.specs()[3].default_value, "enlarge");
  EXPECT_EQ(p.resolved().dump(),
            R"({"a":5,"b":7,"mode":"slow","congestion":"enlarge","congestion.radius":4})");
}

TEST(Params, RegisteredDefaultsAreCheckedLikeValues) {
  Params p = Params::from_yaml(YAML::Node(), "planner 'x'");
  p.set_defaults({{"n", "0"}, {"typo", "1"}}, "defaults of 'x2'");
  EXPECT_EQ(error_of([&] { p.get<int>("n", 1, "", at_least(1)); }),
            "defaults of 'x2': planner 'x': parameter 'n' expects an int >= 1, got 0");
  EXPECT_EQ(p.unused_defaults(), (std::vector<std::string>{"typo"}));
  // An unused default is not the user's mistake: finish() does not reject it.
  EXPECT_EQ(error_of([&] { p.finish(); }), "no error");
}

TEST(Params, NestedComponentKeys) {
  // {congestion: {name: enlarge, max_rounds: 3}} is congestion=enlarge, congestion.max_rounds=3.
  Params p = Params::from_yaml(
      YAML::Load("{horizon: 4, congestion: {name: enlarge, max_rounds: 3}}"), "planner 'fhhf'");
  EXPECT_EQ(p.get<int>("horizon", 8, ""), 4);
  EXPECT_EQ(p.component("congestion", "none", "congestion module"), "enlarge");
  Params child = p.child("congestion");
  EXPECT_EQ(child.get<int>("max_rounds", 1, "rounds"), 3);
  EXPECT_EQ(child.get<int>("radius", 2, "radius"), 2);
  p.finish();
  EXPECT_EQ(
      p.resolved().dump(),
      R"({"horizon":4,"congestion":"enlarge","congestion.max_rounds":3,"congestion.radius":2})");
  EXPECT_EQ(p.components().dump(), R"({"congestion":"enlarge"})");
  EXPECT_EQ(p.specs()[1].type, "component:congestion");
}

TEST(Params, FlatAndNestedFormsAreTheSame) {
  Params p = Params::from_yaml(YAML::Node(), "planner 'fhhf'");
  p.set("congestion", "enlarge");
  p.set("congestion.max_rounds", "3");
  EXPECT_EQ(p.component("congestion", "none", ""), "enlarge");
  EXPECT_EQ(p.child("congestion").get<int>("max_rounds", 1, ""), 3);
  p.finish();
}

TEST(Params, UnknownNestedKeyListsTheNestedAcceptedKeys) {
  Params p = Params::from_yaml(YAML::Load("{congestion: {name: enlarge, max_round: 3}}"),
                               "planner 'fhhf'", "f.yaml");
  p.component("congestion", "none", "");
  p.child("congestion").get<int>("max_rounds", 1, "");
  EXPECT_EQ(error_of([&] { p.finish(); }),
            "f.yaml:1: planner 'fhhf': unknown parameter 'congestion.max_round'; accepted: "
            "congestion, congestion.max_rounds");
}

TEST(Params, ComponentGivenTwice) {
  Params p = Params::from_yaml(YAML::Node(), "planner 'fhhf'");
  p.set("congestion", "enlarge");
  EXPECT_EQ(error_of([&] { p.set("congestion.name", "none"); }),
            "--set: planner 'fhhf': component 'congestion' given twice ('congestion' and "
            "'congestion.name')");
}

TEST(Params, SetParsesYamlScalars) {
  Params p;
  p.set("i", "42");
  p.set("s", "hello world");
  p.set("b", "false");
  p.set("empty", "");
  EXPECT_EQ(p.get<int>("i", 0, ""), 42);
  EXPECT_EQ(p.get<std::string>("s", "", ""), "hello world");
  EXPECT_FALSE(p.get<bool>("b", true, ""));
  EXPECT_EQ(p.get<std::string>("empty", "x", ""), "");
}

TEST(CliSets, SplitsAtTheFirstEquals) {
  const auto sets = cli::parse_sets({"a=1", "b.c=x=y", "d="});
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_EQ(sets[0], (std::pair<std::string, std::string>{"a", "1"}));
  EXPECT_EQ(sets[1], (std::pair<std::string, std::string>{"b.c", "x=y"}));
  EXPECT_EQ(sets[2], (std::pair<std::string, std::string>{"d", ""}));
  EXPECT_EQ(error_of([] { cli::parse_sets({"novalue"}); }), "--set 'novalue': expected key=value");
  EXPECT_EQ(error_of([] { cli::parse_sets({"=1"}); }), "--set '=1': expected key=value");
}

}  // namespace
}  // namespace mapfbench
