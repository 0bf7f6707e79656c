#include "ibis/localisation/localisation_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ibis::localisation {
namespace {

TEST(LocalisationMetrics, RmseMaxHandoverAndTeleopDistance) {
  LocalisationMetrics m;
  // Errors 5 m (3-4-5), then 0 m three times: RMSE = sqrt(25/4), max 5.
  m.add(0.0, Pose2{3, 4, 0}, Pose2{0, 0, 0}, false);
  m.add(1.0, Pose2{1, 0, 0}, Pose2{1, 0, 0}, false);
  // Teleoperation from t = 2 s: 1 m + 1 m of ground-truth travel.
  m.add(2.0, Pose2{2, 0, 0}, Pose2{2, 0, 0}, true);
  m.add(3.0, Pose2{3, 0, 0}, Pose2{3, 0, 0}, true);
  const LocalisationSummary s = m.summary();
  EXPECT_EQ(s.samples, 4);
  EXPECT_NEAR(s.loc_rmse_m, std::sqrt(25.0 / 4.0), 1e-12);
  EXPECT_NEAR(s.loc_max_error_m, 5.0, 1e-12);
  EXPECT_EQ(s.handover_t_s, 2.0);
  EXPECT_NEAR(s.teleop_distance_m, 2.0, 1e-12);
  EXPECT_NEAR(s.teleop_time_s, 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(LocalisationMetrics{}.summary().handover_t_s));
}

}  // namespace
}  // namespace ibis::localisation
