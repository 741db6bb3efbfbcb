// Registries: name lookup with "unknown ...; available: ..." errors, duplicate names, one class
// under several names with per-name defaults, and the self-description `mapfbench list` prints.
#include "mapfbench/registry.hpp"

#include <gtest/gtest.h>

#include "mapfbench/harness/component_catalog.hpp"
#include "mapfbench/planner.hpp"

namespace mapfbench {
namespace {

// A role that exists only in the tests.
struct TestWidget {
  static constexpr const char* kRole = "test_widget";
  virtual ~TestWidget() = default;
  virtual int value() const = 0;
};

class ConstWidget final : public TestWidget {
 public:
  ConstWidget(Params& p, const Context& ctx)
      : value_(p.get<int>("value", 3, "the value", in_range(-5, 50)) + int(ctx.seed)) {}
  int value() const override { return value_; }

 private:
  int value_;
};

class PickyWidget final : public TestWidget {
 public:
  PickyWidget(Params& p, const Context&) {
    if (p.get<int>("size", 0, "must be set") <= 0) throw Error("test_widget 'picky': size <= 0");
  }
  int value() const override { return 0; }
};

}  // namespace

MAPFBENCH_REGISTER(TestWidget, ConstWidget, "const", "returns its value parameter plus the seed")
MAPFBENCH_REGISTER(TestWidget, ConstWidget, "const_ten", "const with value 10", {"value", "10"})
MAPFBENCH_REGISTER(TestWidget, ConstWidget, "const_bad", "const with a misspelt default",
                   {"valeu", "10"})
MAPFBENCH_REGISTER(TestWidget, PickyWidget, "picky", "cannot be built with defaults")

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Registry, CreatesByNameWithParamsAndContext) {
  auto& reg = Registry<TestWidget>::instance();
  EXPECT_TRUE(reg.contains("const"));
  EXPECT_EQ(reg.names(), (std::vector<std::string>{"const", "const_bad", "const_ten", "picky"}));
  EXPECT_EQ(reg.doc("const"), "returns its value parameter plus the seed");
  Params p;
  p.set("value", "10");
  EXPECT_EQ(reg.create("const", p, Context{5, 1})->value(), 15);
  p.finish();
}

TEST(Registry, UnknownNameListsTheRegisteredOnes) {
  Params p;
  EXPECT_EQ(error_of([&] { Registry<TestWidget>::instance().create("cosnt", p, Context{}); }),
            "unknown test_widget 'cosnt'; available: const, const_bad, const_ten, picky");
}

TEST(Registry, UnknownPlannerListsEveryRegisteredPlanner) {
  const auto& reg = Registry<Planner>::instance();
  std::string list;
  for (const auto& n : reg.names()) list += (list.empty() ? "" : ", ") + n;
  EXPECT_NE(list.find("pibt"), std::string::npos);
  Params p;
  EXPECT_EQ(error_of([&] { reg.create("nope", p, Context{}); }),
            "unknown planner 'nope'; available: " + list);
}

TEST(Registry, DuplicateNameIsAnError) {
  EXPECT_EQ(error_of([] {
              Registry<TestWidget>::instance().add(
                  "const", "again", [](Params& p, const Context& c) {
                    return std::unique_ptr<TestWidget>(std::make_unique<ConstWidget>(p, c));
                  });
            }),
            "duplicate registration of test_widget 'const'");
}

TEST(Registry, OneClassUnderSeveralNamesWithTheirOwnDefaults) {
  auto& reg = Registry<TestWidget>::instance();
  Params ten;
  EXPECT_EQ(reg.create("const_ten", ten, Context{2, 1})->value(), 12);
  ten.finish();
  EXPECT_EQ(ten.specs()[0].default_value, "10");
  EXPECT_EQ(ten.resolved().dump(), R"({"value":10})");
  Params given;
  given.set("value", "1");
  EXPECT_EQ(reg.create("const_ten", given, Context{})->value(), 1);  // a given value still wins
  Params plain;
  EXPECT_EQ(reg.create("const", plain, Context{})->value(), 3);  // the class's own default
  Params out_of_range;
  out_of_range.set("value", "51", "--set value");
  EXPECT_EQ(error_of([&] { reg.create("const_ten", out_of_range, Context{}); }),
            "--set value: parameters: parameter 'value' expects an int in [-5, 50], got 51");
}

TEST(Registry, RemoveUnregistersAndFreesTheName) {
  auto& reg = Registry<TestWidget>::instance();
  reg.add("runtime", "added at run time", [](Params& p, const Context& c) {
    return std::unique_ptr<TestWidget>(std::make_unique<ConstWidget>(p, c));
  });
  EXPECT_TRUE(reg.contains("runtime"));
  EXPECT_TRUE(reg.remove("runtime"));
  EXPECT_FALSE(reg.contains("runtime"));
  EXPECT_FALSE(reg.remove("runtime"));
  EXPECT_EQ(reg.names(), (std::vector<std::string>{"const", "const_bad", "const_ten", "picky"}));
  Params p;
  EXPECT_EQ(error_of([&] { reg.create("runtime", p, Context{}); }),
            "unknown test_widget 'runtime'; available: const, const_bad, const_ten, picky");
  // The name can be registered again (a notebook cell re-run after an unregister).
  reg.add("runtime", "again", [](Params& q, const Context& c) {
    return std::unique_ptr<TestWidget>(std::make_unique<ConstWidget>(q, c));
  });
  EXPECT_EQ(reg.doc("runtime"), "again");
  EXPECT_TRUE(reg.remove("runtime"));
}

TEST(Registry, DescribeReportsParametersAndFactoriesThatNeedThem) {
  const Json d = Registry<TestWidget>::instance().describe();
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0]["name"], "const");
  EXPECT_EQ(
      d[0]["params"][0].dump(),
      R"({"key":"value","type":"int","default":"3","range":"in [-5, 50]","doc":"the value"})");
  EXPECT_EQ(d[1]["name"], "const_bad");
  EXPECT_EQ(d[1]["params"][0]["doc"],
            "cannot describe: the registered defaults of test_widget 'const_bad': no parameter "
            "'valeu'");
  EXPECT_EQ(d[2]["name"], "const_ten");
  EXPECT_EQ(d[2]["params"][0]["default"], "10");
  EXPECT_EQ(d[3]["name"], "picky");
  EXPECT_EQ(d[3]["params"][0]["doc"], "cannot describe: test_widget 'picky': size <= 0");
}

// Every real component builds with its defaults and reads every default it registers.
TEST(ComponentCatalog, EveryRegisteredComponentDescribesItself) {
  for (const auto& role : component_catalog()) {
    if (role["role"] == "test_widget") continue;
    for (const auto& c : role["components"])
      for (const auto& p : c["params"])
        EXPECT_NE(p["key"], "?") << role["role"] << " '" << c["name"] << "': " << p["doc"];
  }
}

TEST(ComponentCatalog, ListsPlannersFirstThenEveryRole) {
  const Json cat = component_catalog();
  ASSERT_FALSE(cat.empty());
  EXPECT_EQ(cat[0]["role"], "planner");
  bool widget = false, pibt = false;
  for (const auto& role : cat) {
    if (role["role"] == "test_widget") widget = true;
    for (const auto& c : role["components"])
      if (role["role"] == "planner" && c["name"] == "pibt") {
        pibt = true;
        EXPECT_EQ(c["params"][0]["key"], "max_steps");
      }
  }
  EXPECT_TRUE(widget);
  EXPECT_TRUE(pibt);
}

}  // namespace
}  // namespace mapfbench
