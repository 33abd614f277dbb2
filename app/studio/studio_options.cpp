#include "app/studio/studio_options.h"

#include <charconv>
#include <sstream>

namespace parkmap::studio {

namespace {

bool parse_int(const std::string& s, int& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc{} && r.ptr == end;
}

std::optional<QSize> parse_size(const std::string& s) {
  const auto x = s.find('x');
  int w = 0, h = 0;
  if (x == std::string::npos || !parse_int(s.substr(0, x), w) || !parse_int(s.substr(x + 1), h)) {
    return std::nullopt;
  }
  if (w < 64 || h < 64 || w > 8192 || h > 8192) return std::nullopt;
  return QSize(w, h);
}

}  // namespace

std::string studio_usage() {
  std::ostringstream os;
  os << "usage: parkmap-studio [[--log] LOG] [--port P [--baud B] [--odom-udp PORT]]\n"
        "                      [--params FILE] [--reference-map MAP.json] [--play [--loop]]\n"
        "                      [--frame K --screenshot OUT.png [--size WxH] [--fit-map]]\n"
        "                      [--layers L,...]\n"
        "                      [--screenshots DIR]\n"
        "Watch and tune parkmap's vehicle detection and FastSLAM on a log or a live scanner.\n"
        "Without a log or port it opens and plays the bundled demo log.\n"
        "  --log LOG          CARMEN (.log/.gz), Victoria Park (zip), DP-SLAM or native log\n"
        "  --port P           a SICK LMS 2xx on serial port P (live; laser-only motion\n"
        "                     unless --odom-udp is given)\n"
        "  --baud B           session baud rate: 9600, 19200, 38400 (default) or 500000\n"
        "  --odom-udp PORT    live odometry datagrams \"ODOM t x y theta\" on 127.0.0.1:PORT\n"
        "  --params FILE      start with these parameters (JSON, see parkmap params)\n"
        "  --reference-map M  compare with an earlier visit's map.json (grid.yaml beside it):\n"
        "                     changes and bays layers, counts in the statistics; the run is\n"
        "                     tracked live in its structure.csv (or grid), from its origin\n"
        "  --frame K          start at scan K (0-based, or 'last'); the scan --screenshot shows\n"
        "  --play             start playing (the default without a log)\n"
        "  --loop             play the log again from the start at its end\n"
        "  --screenshot OUT   render the window to OUT.png and exit\n"
        "  --size WxH         window size for screenshots (default 1600x1000)\n"
        "  --fit-map          --screenshot frames everything shown (the whole map so far)\n"
        "                     instead of the current scan\n"
        "  --layers L,...     visible scene layers:";
  for (const auto& info : layer_infos()) os << ' ' << info.name;
  os << "\n                     (default: all but";
  for (const auto& info : layer_infos()) {
    if (!info.on_by_default) os << ' ' << info.name;
  }
  os << ")\n"
        "  --screenshots DIR  write the README screenshot set into DIR and exit\n"
        "  --help, --version\n";
  return os.str();
}

ParsedOptions parse_studio_options(const std::vector<std::string>& args) {
  ParsedOptions out;
  StudioOptions& o = out.options;
  bool has_baud = false;
  auto fail = [&](std::string msg) {
    out.error = std::move(msg);
    return out;
  };
  for (size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];
    std::string value;
    bool has_inline = false;
    if (a.rfind("--", 0) == 0) {
      if (const auto eq = a.find('='); eq != std::string::npos) {
        value = a.substr(eq + 1);
        a = a.substr(0, eq);
        has_inline = true;
      }
    }
    auto take = [&](std::string& dst) -> bool {
      if (has_inline) {
        dst = value;
        return true;
      }
      if (i + 1 >= args.size()) return false;
      dst = args[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--version") {
      o.version = true;
    } else if (a == "--play") {
      o.play = true;
    } else if (a == "--loop") {
      o.loop = true;
    } else if (a == "--fit-map") {
      o.fit_map = true;
    } else if (a == "--log" || a == "--port" || a == "--params" || a == "--reference-map" ||
               a == "--screenshot" || a == "--screenshots" || a == "--frame" || a == "--size" ||
               a == "--layers" || a == "--baud" || a == "--odom-udp") {
      if (!take(v)) return fail(a + ": expected a value");
      if (a == "--log") o.log = v;
      if (a == "--port") o.port = v;
      if (a == "--params") o.params = v;
      if (a == "--reference-map") o.reference_map = v;
      if (a == "--screenshot") o.screenshot = v;
      if (a == "--screenshots") o.screenshots_dir = v;
      if (a == "--frame") {
        int k = 0;
        if (v == "last") {
          k = kLastFrame;
        } else if (!parse_int(v, k) || k < 0) {
          return fail("--frame: expected a scan index >= 0 or 'last', got '" + v + "'");
        }
        o.frame = k;
      }
      if (a == "--baud") {
        has_baud = true;
        int b = 0;
        if (!parse_int(v, b) || (b != 9600 && b != 19200 && b != 38400 && b != 500000)) {
          return fail("--baud: expected 9600, 19200, 38400 or 500000, got '" + v + "'");
        }
        o.baud = b;
      }
      if (a == "--odom-udp") {
        int p = 0;
        if (!parse_int(v, p) || p < 1 || p > 65535) {
          return fail("--odom-udp: expected a UDP port 1..65535, got '" + v + "'");
        }
        o.odom_udp_port = p;
      }
      if (a == "--size") {
        const auto s = parse_size(v);
        if (!s) return fail("--size: expected WxH with 64..8192 pixels each, got '" + v + "'");
        o.size = *s;
      }
      if (a == "--layers") {
        std::vector<LayerId> layers;
        std::stringstream ss(v);
        std::string name;
        while (std::getline(ss, name, ',')) {
          if (name.empty()) continue;
          const auto id = layer_from_name(name);
          if (!id) return fail("--layers: unknown layer '" + name + "'");
          layers.push_back(*id);
        }
        o.layers = std::move(layers);
      }
    } else if (a.rfind("-", 0) == 0 && a.size() > 1) {
      return fail("unknown option " + a);
    } else if (o.log.empty()) {
      o.log = a;
    } else {
      return fail("unexpected argument '" + a + "' (one log only)");
    }
  }
  if (!o.log.empty() && !o.port.empty()) return fail("give either a log or --port, not both");
  if (o.port.empty() && (has_baud || o.odom_udp_port > 0)) {
    return fail("--baud and --odom-udp need --port");
  }
  return out;
}

}  // namespace parkmap::studio
