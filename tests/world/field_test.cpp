#include "core/world/field.hpp"

#include <gtest/gtest.h>

namespace autocolor::world {
namespace {

TEST(Field, StandardLinesCoverBoundaryCentreAndPenaltyBoxes) {
  FieldStructure field;
  add_standard_lines(field);
  EXPECT_EQ(field.line_segments.size(), 11u);
  EXPECT_TRUE(field.on_line({0, 0}));              // centre line
  EXPECT_TRUE(field.on_line({2700, 500}));         // goal line
  EXPECT_TRUE(field.on_line({2050, 0}));           // penalty box front edge at 2700 - 650
  EXPECT_TRUE(field.on_line({0.0, 180.0}));        // centre circle where it crosses the centre line
  EXPECT_TRUE(field.on_line({127.28, 127.28}));    // on the circle, off the centre line
  EXPECT_FALSE(field.on_line({1000, 1000}));
  EXPECT_FALSE(field.on_line({127.28 + 20, 127.28 + 20}));
  EXPECT_TRUE(field.on_line({1000, 1800 + 12}));   // within half the 25 mm width of the side line
  EXPECT_FALSE(field.on_line({1000, 1800 + 13}));
}

TEST(Field, FindsObjectsByIdAndColor) {
  FieldStructure field;
  field.objects.push_back({.id = "beacon-py", .kind = ObjectKind::Beacon,
                           .bands = {{FieldColor::Yellow, 200, 300}, {FieldColor::Pink, 300, 400}}});
  field.objects.push_back({.id = "goal-yellow", .kind = ObjectKind::Goal, .bands = {{FieldColor::Yellow, 0, 300}}});
  EXPECT_EQ(field.find("goal-yellow"), &field.objects[1]);
  EXPECT_EQ(field.find("nothing"), nullptr);
  EXPECT_EQ(field.objects_with_color(FieldColor::Yellow).size(), 2u);
  EXPECT_EQ(field.objects_with_color(FieldColor::Pink).size(), 1u);
  EXPECT_EQ(field.objects_with_color(FieldColor::Blue).size(), 0u);
  EXPECT_DOUBLE_EQ(field.objects[0].top_mm(), 400);
}

}  // namespace
}  // namespace autocolor::world
