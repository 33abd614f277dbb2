// The File > Export dialog: its request round-trips, and the WGS84 origin field is validated.
#include "app/studio/export_dialog.h"

#include <gtest/gtest.h>

#include <QLineEdit>

#include "tests/widgets/gui_test_env.h"

namespace parkmap::studio {
namespace {

TEST(ExportDialog, RequestRoundTripsThroughTheDialog) {
  PARKMAP_REQUIRE_DISPLAY();
  ExportDialog dialog;
  StateExportRequest r;
  r.dir = "/tmp/parkmap-export";
  r.formats = {"json", "png"};
  r.scan_points = true;
  r.options.png_px_per_m = 35.0;
  r.options.origin = GeoOrigin{45.1885, 5.7245, 90.0};
  dialog.set_request(r);
  const StateExportRequest back = dialog.request();
  EXPECT_EQ(back.dir, r.dir);
  EXPECT_EQ(back.formats, QStringList({"json", "png"}));
  EXPECT_TRUE(back.scan_points);
  EXPECT_DOUBLE_EQ(back.options.png_px_per_m, 35.0);
  ASSERT_TRUE(back.options.origin);
  EXPECT_DOUBLE_EQ(back.options.origin->lat_deg, 45.1885);
  EXPECT_DOUBLE_EQ(back.options.origin->lon_deg, 5.7245);
  EXPECT_DOUBLE_EQ(back.options.origin->heading_deg, 90.0);
  EXPECT_TRUE(dialog.origin_error().isEmpty());
}

TEST(ExportDialog, BadOriginIsReportedAndNotUsed) {
  PARKMAP_REQUIRE_DISPLAY();
  ExportDialog dialog;
  StateExportRequest r;
  r.dir = "/tmp/x";
  dialog.set_request(r);
  auto* origin = dialog.findChild<QLineEdit*>("origin");
  ASSERT_NE(origin, nullptr);
  origin->setText("95,5,0");  // latitude out of range
  EXPECT_TRUE(dialog.origin_error().contains("LAT,LON,HEADING_DEG"));
  EXPECT_FALSE(dialog.request().options.origin.has_value());
  origin->setText("");  // empty: local metres
  EXPECT_TRUE(dialog.origin_error().isEmpty());
}

}  // namespace
}  // namespace parkmap::studio
