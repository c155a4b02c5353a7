#include "core/planning/learnability.hpp"

#include <gtest/gtest.h>

#include "tests/planning/default_field.hpp"

namespace autocolor::planning {
namespace {

using world::deg_to_rad;

const world::FieldStructure kField = test::default_field();

int index_of(const std::string& id) { return static_cast<int>(kField.find(id) - kField.objects.data()); }

TEST(StructureRule, PinkNeedsTheOtherBandOfItsBeacon) {
  const world::FieldObject& pink_over_yellow = kField.objects[static_cast<std::size_t>(index_of("beacon-pink-yellow"))];
  // bands: 0 yellow (lowest, above the white pole), 1 pink.
  EXPECT_FALSE(band_offers_color(pink_over_yellow, 1, kKnownBeforeMoving));
  EXPECT_TRUE(band_offers_color(pink_over_yellow, 1, kKnownBeforeMoving.with(FieldColor::Yellow)));
  EXPECT_FALSE(band_offers_color(pink_over_yellow, 1, kKnownBeforeMoving.with(FieldColor::Blue)));
  // The yellow band touches the pink band and the white pole.
  EXPECT_FALSE(band_offers_color(pink_over_yellow, 0, kKnownBeforeMoving));
  EXPECT_TRUE(band_offers_color(pink_over_yellow, 0, kKnownBeforeMoving.with(FieldColor::Pink)));
  EXPECT_FALSE(band_offers_color(pink_over_yellow, 0, ColorSet{FieldColor::Pink}));  // white unknown
  // A goal's single band offers its color with nothing else known.
  EXPECT_TRUE(band_offers_color(kField.objects[static_cast<std::size_t>(index_of("goal-yellow"))], 0, ColorSet{}));
}

TEST(StructureRule, NoPinkBandOnTheDefaultFieldIsLearnableFirst) {
  for (const world::FieldObject& object : kField.objects)
    for (int band = 0; band < static_cast<int>(object.bands.size()); ++band)
      if (object.bands[static_cast<std::size_t>(band)].color == FieldColor::Pink) {
        EXPECT_FALSE(band_offers_color(object, band, kKnownBeforeMoving)) << object.id;
      }
}

TEST(Visibility, MidfieldFacingTheYellowGoalSeesIt) {
  const ViewOptions options;
  const auto view = best_learnable_view(kField, FieldColor::Yellow, kKnownBeforeMoving, {0, 0, 0}, options);
  ASSERT_TRUE(view);
  EXPECT_EQ(kField.objects[static_cast<std::size_t>(view->object)].id, "goal-yellow");
  // The camera sits 150 mm ahead of the body centre: 2700 mm to the goal's centre.
  // 800 mm wide and 300 mm tall at ≈2.7 m: about 192·800/2700 ≈ 57 px by 192·300/2700 ≈ 21 px.
  EXPECT_NEAR(view->range_mm, 2700, 2);
  EXPECT_GT(view->area_px, 0.7 * 57 * 21);
  EXPECT_LT(view->area_px, 1.6 * 57 * 21);
  EXPECT_DOUBLE_EQ(view->inside_share, 1.0);
  // Facing the blue goal from the same spot sees blue, not yellow.
  EXPECT_FALSE(best_learnable_view(kField, FieldColor::Yellow, kKnownBeforeMoving, {0, 0, deg_to_rad(180)}, options));
  EXPECT_TRUE(best_learnable_view(kField, FieldColor::Blue, kKnownBeforeMoving, {0, 0, deg_to_rad(180)}, options));
}

TEST(Visibility, FacingTheSideLineBetweenTheBeaconsSeesNothing) {
  // From (0, 1500) facing +y the nearest beacons lie 72° off the axis, beyond the 28.45° half field of view.
  const ViewOptions options;
  for (FieldColor color : kPlannedColors)
    EXPECT_TRUE(usable_views(kField, color, {0, 1500, deg_to_rad(90)}, options).empty()) << color::name_of(color);
}

TEST(Visibility, TooCloseOrOutOfFrameIsNotUsable) {
  const ViewOptions options;
  // 100 mm in front of a beacon: closer than the minimum range and far larger than the image.
  const int beacon = index_of("beacon-pink-yellow");
  const BandView near = view_band(kField, beacon, 1, {1350, 1950 - 50 - 100 - 150, deg_to_rad(90)}, 0, options);
  EXPECT_FALSE(near.usable);
  // A beacon at 1.5 m straight ahead is usable; turned 40° away (beyond the half field of view) it is not.
  const BandView ahead = view_band(kField, beacon, 1, {1350, 1950 - 1500, deg_to_rad(90)}, 0, options);
  EXPECT_TRUE(ahead.usable);
  const BandView aside = view_band(kField, beacon, 1, {1350, 1950 - 1500, deg_to_rad(130)}, 0, options);
  EXPECT_FALSE(aside.usable);
  // A head pan brings it back.
  EXPECT_TRUE(view_band(kField, beacon, 1, {1350, 1950 - 1500, deg_to_rad(130)}, deg_to_rad(-40), options).usable);
}

TEST(Visibility, ABandSoNearThatPositionErrorPushesItsAnchorOutOfTheSearchIsNotUsable) {
  // 200 mm of position error across the sight line moves a beacon at camera range r by fx·200/r px; its anchor
  // (the touching band) is found while that is at most the 40 px search plus the band's width fx·100/r, i.e.
  // from r = fx·(200 - 100)/40 = 480 mm on.
  const ViewOptions options;
  const double closed_form_mm =
      options.intrinsics.fx() * (options.look_position_error_mm - 100) / options.anchor_search_px;
  ASSERT_NEAR(closed_form_mm, 480, 1);
  const int beacon = index_of("beacon-pink-yellow");
  const Eigen::Vector2d position = kField.objects[static_cast<std::size_t>(beacon)].position;
  int near_seen = 0, beyond_seen = 0;
  for (double distance = 300; distance <= 900; distance += 10) {  // body to beacon, facing it from the field
    const BandView view = view_band(kField, beacon, 1, {position.x() - distance, position.y(), 0}, 0, options);
    ASSERT_GT(view.range_mm, 0);
    if (view.range_mm < 0.97 * closed_form_mm) {
      ++near_seen;
      EXPECT_FALSE(view.anchor_reachable) << view.range_mm;
      EXPECT_FALSE(view.usable) << view.range_mm;
    } else if (view.range_mm > 1.03 * closed_form_mm) {
      ++beyond_seen;
      EXPECT_TRUE(view.anchor_reachable) << view.range_mm;
      EXPECT_TRUE(view.usable) << view.range_mm;
    }
  }
  EXPECT_GT(near_seen, 5);
  EXPECT_GT(beyond_seen, 5);
  // Without position error nothing is too near for the anchor, and a goal (no touching band) needs none.
  ViewOptions exact = options;
  exact.look_position_error_mm = 0;
  EXPECT_TRUE(view_band(kField, beacon, 1, {position.x() - 450, position.y(), 0}, 0, exact).anchor_reachable);
  const int goal = index_of("goal-yellow");
  const Eigen::Vector2d goal_position = kField.objects[static_cast<std::size_t>(goal)].position;
  EXPECT_TRUE(view_band(kField, goal, 0, {goal_position.x() - 700, goal_position.y(), 0}, 0, options).anchor_reachable);
}

}  // namespace
}  // namespace autocolor::planning
