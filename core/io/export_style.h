#pragma once
// Colours shared by the raster and vector exporters, matching the studio's palette
// (widgets/palette.h: map_vehicle, trunk, mean_trajectory, background) so an export looks like
// the view.
#include <cstdint>
#include <string>

namespace parkmap::export_style {

struct Rgb {
  uint8_t r, g, b;
  // "#rrggbb" for SVG.
  std::string hex() const {
    static const char* digits = "0123456789abcdef";
    std::string s = "#";
    for (uint8_t c : {r, g, b}) {
      s += digits[c >> 4];
      s += digits[c & 15];
    }
    return s;
  }
};

inline constexpr Rgb kBackground{250, 250, 247};
inline constexpr Rgb kVehicleFill{153, 201, 165};  // map_vehicle at 40% over white
inline constexpr Rgb kVehicleStroke{0, 120, 60};   // map_vehicle
inline constexpr Rgb kTreeFill{217, 186, 171};     // trunk at 40% over white
inline constexpr Rgb kTreeStroke{160, 82, 45};     // trunk
inline constexpr Rgb kTrajectory{0, 150, 200};     // mean_trajectory
inline constexpr Rgb kScanPoints{150, 150, 150};
inline constexpr Rgb kText{20, 20, 20};
inline constexpr Rgb kAxisX{200, 30, 30};
inline constexpr Rgb kAxisY{30, 150, 30};
// The occupancy grid under the map (core/io/grid_drawing.h): free white, walls dark, the
// unseen cells of its rectangle a light grey a little darker than the background.
inline constexpr Rgb kGridFree{255, 255, 255};
inline constexpr Rgb kGridOccupied{70, 70, 70};
inline constexpr Rgb kGridUnknown{228, 228, 224};

// A tree is drawn as a disc of its fitted diameter, but never smaller than this radius (in
// pixels of the SVG or PNG), so a thin trunk at a coarse resolution stays visible.
inline constexpr double kTreeMinRadiusPx = 2.0;

}  // namespace parkmap::export_style
