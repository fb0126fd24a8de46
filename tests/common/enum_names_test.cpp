// EnumNames: printing and parsing round-trip every value; an unknown name lists the valid ones.
#include "common/enum_names.hpp"

#include <gtest/gtest.h>

namespace {

enum class Fruit { apple, blood_orange, fig };
constexpr auto kFruitNames = icub::enum_names<Fruit>(
    "fruit", {{Fruit::apple, "apple"}, {Fruit::blood_orange, "blood-orange"}, {Fruit::fig, "fig"}});

TEST(EnumNames, PrintAndParseRoundTripEveryValue) {
  EXPECT_EQ(kFruitNames.values().size(), 3u);
  for (const Fruit fruit : kFruitNames.values())
    EXPECT_EQ(kFruitNames.parse(kFruitNames.print(fruit)), fruit);
  EXPECT_EQ(kFruitNames.print(Fruit::blood_orange), "blood-orange");
  static_assert(kFruitNames.name_of(Fruit::fig) == "fig");
  EXPECT_EQ(kFruitNames.names(), (std::vector<std::string>{"apple", "blood-orange", "fig"}));
}

TEST(EnumNames, AnUnknownNameIsAUsageErrorListingTheValidNames) {
  try {
    kFruitNames.parse("pear");
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.kind(), icub::Error::Kind::bad_usage);
    EXPECT_EQ(e.message(), "unknown fruit 'pear' (expected apple, blood-orange or fig)");
    EXPECT_FALSE(e.field().has_value());  // the caller names the field
  }
  EXPECT_THROW(kFruitNames.parse("Apple"), icub::Error);  // names are case-sensitive
  EXPECT_THROW(kFruitNames.parse(""), icub::Error);
}

TEST(EnumNames, ListsWithAnySeparator) {
  EXPECT_EQ(kFruitNames.list(), "apple, blood-orange or fig");
  EXPECT_EQ(kFruitNames.list(" | ", " | "), "apple | blood-orange | fig");
  EXPECT_EQ(kFruitNames.what(), "fruit");
}

}  // namespace
