// CARMEN parsing throughput (target >= 50 MB/s of uncompressed log text), on the real
// freiburg-079 log (4791 scans x 360 beams): from a plain-text copy (parsing alone) and from the
// original gzip file (inflate + parsing). Also the Victoria Park zip reader.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/io/carmen_reader.h"
#include "core/io/line_reader.h"
#include "core/io/victoria_park_reader.h"

namespace parkmap {
namespace {

// $PARKMAP_DATA overrides the build's default data folder, as for the tests (README).
std::string data_file(const std::string& rel) {
  const char* env = std::getenv("PARKMAP_DATA");
  return (env != nullptr && *env != '\0' ? std::string(env) : std::string(PARKMAP_TEST_DATA_DIR)) +
         "/" + rel;
}

const std::string kFreiburgGz = "carmen/freiburg-079-corrected.log.gz";

// A plain copy of the log in the temp folder, made once and removed at exit.
struct PlainCopy {
  std::string path;
  int64_t bytes = 0;
  PlainCopy() {
    path = (std::filesystem::temp_directory_path() /
            ("parkmap-bench-freiburg-" + std::to_string(::getpid()) + ".log"))
               .string();
    std::ofstream out(path, std::ios::binary);
    LineReader lines(data_file(kFreiburgGz));
    while (auto l = lines.next()) out << *l << '\n';
    out.close();
    bytes = static_cast<int64_t>(std::filesystem::file_size(path));
  }
  ~PlainCopy() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

const PlainCopy& plain_freiburg() {
  static const PlainCopy copy;
  return copy;
}

void read_all(ScanSource& src, benchmark::State& state) {
  int64_t scans = 0;
  while (auto rec = src.next()) {
    benchmark::DoNotOptimize(rec->scan.ranges_m.data());
    ++scans;
  }
  state.counters["scans"] = static_cast<double>(scans);
}

void BM_CarmenParsePlainText(benchmark::State& state) {
  const PlainCopy& plain = plain_freiburg();
  for (auto _ : state) {
    CarmenReader reader(plain.path);
    read_all(reader, state);
  }
  state.SetBytesProcessed(state.iterations() * plain.bytes);
}
BENCHMARK(BM_CarmenParsePlainText)->Unit(benchmark::kMillisecond);

void BM_CarmenParseGzip(benchmark::State& state) {
  const int64_t bytes = plain_freiburg().bytes;  // uncompressed text bytes
  for (auto _ : state) {
    CarmenReader reader(data_file(kFreiburgGz));
    read_all(reader, state);
  }
  state.SetBytesProcessed(state.iterations() * bytes);
}
BENCHMARK(BM_CarmenParseGzip)->Unit(benchmark::kMillisecond);

void BM_VictoriaParkZip(benchmark::State& state) {
  constexpr int64_t kLaserAndDrsBytes = 15549751 + 1468022;  // uncompressed entry sizes
  for (auto _ : state) {
    VictoriaParkReader reader(data_file("victoria_park/victoria_park_ascii.zip"));
    read_all(reader, state);
  }
  state.SetBytesProcessed(state.iterations() * kLaserAndDrsBytes);
}
BENCHMARK(BM_VictoriaParkZip)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace parkmap
