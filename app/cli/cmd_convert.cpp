// parkmap convert NATIVE --out LOG: a native LMS recording -> a CARMEN log (ODOM +
// ROBOTLASER1; gzip when LOG ends in .gz), written atomically.
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/atomic_file.h"
#include "core/io/carmen_writer.h"
#include "core/io/native_log_reader.h"
#include "core/sim/gzip_ostreambuf.h"

namespace parkmap::cli {

int cmd_convert(const Argv& argv, std::ostream& out, std::ostream& err) {
  const Args args(argv, {"out"}, {});
  if (args.positionals().size() != 1) throw UsageError("expected one NATIVE recording");
  const std::string in_path = args.positionals()[0];
  const std::string out_path = args.required("out");
  NativeLogReader reader(in_path);
  int64_t scans = 0;
  const bool gz = out_path.size() > 3 && out_path.ends_with(".gz");
  write_file_atomically(out_path, [&](std::ostream& file) {
    std::unique_ptr<GzipOstreambuf> gzbuf;
    std::unique_ptr<std::ostream> gzstream;
    if (gz) {
      gzbuf = std::make_unique<GzipOstreambuf>(file);
      gzstream = std::make_unique<std::ostream>(gzbuf.get());
    }
    std::ostream& os = gz ? *gzstream : file;
    CarmenWriter writer(os);
    writer.comment("converted by parkmap " PARKMAP_VERSION " from the native LMS recording " +
                   in_path);
    bool described = false;
    while (auto rec = reader.next()) {
      if (!described) {
        const auto& s = reader.session();
        writer.comment("LMS 2xx variant " + s.variant.to_string() + ", units " +
                       lms::units_name(s.units) + (s.port.empty() ? "" : ", port " + s.port));
        described = true;
      }
      writer.write(*rec);
      ++scans;
    }
    writer.check(out_path);
    if (gzbuf) {
      os.flush();
      gzbuf->finish();
    }
  });
  const ReadStats& st = reader.stats();
  for (const auto& d : st.diagnostics) err << "parkmap convert: skipped " << d.to_string() << "\n";
  out << "converted " << scans << " scans from " << in_path << " to " << out_path << " ("
      << st.skipped << " lines skipped)\n";
  return kExitOk;
}

}  // namespace parkmap::cli
