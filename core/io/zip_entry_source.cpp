#include "core/io/zip_entry_source.h"

#include <zip.h>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

zip_t* open_archive(const std::string& path) {
  int code = 0;
  zip_t* archive = zip_open(path.c_str(), ZIP_RDONLY, &code);
  if (archive != nullptr) return archive;
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  const std::string why = zip_error_strerror(&error);
  zip_error_fini(&error);
  if (code == ZIP_ER_NOZIP || code == ZIP_ER_INCONS) {
    throw InputError(Diagnostic{path, 0, 0, "not a readable zip archive: " + why});
  }
  throw IoError("cannot open " + path + ": " + why);
}

std::string base_name(const std::string& s) {
  const auto slash = s.find_last_of('/');
  return slash == std::string::npos ? s : s.substr(slash + 1);
}

class ZipEntrySource final : public ByteSource {
 public:
  ZipEntrySource(const std::string& zip_path, const std::string& entry) {
    archive_ = open_archive(zip_path);
    zip_int64_t index = zip_name_locate(archive_, entry.c_str(), ZIP_FL_NOCASE);
    if (index < 0) {
      // Accept the entry inside a top-level folder ("data/LASER.txt").
      const zip_int64_t n = zip_get_num_entries(archive_, 0);
      for (zip_int64_t i = 0; i < n && index < 0; ++i) {
        const char* nm = zip_get_name(archive_, static_cast<zip_uint64_t>(i), 0);
        if (nm != nullptr && base_name(nm) == entry) index = i;
      }
    }
    if (index < 0) {
      zip_close(archive_);
      throw InputError(Diagnostic{zip_path, 0, -1, "zip archive has no entry " + entry});
    }
    name_ = zip_path + ":" + zip_get_name(archive_, static_cast<zip_uint64_t>(index), 0);
    file_ = zip_fopen_index(archive_, static_cast<zip_uint64_t>(index), 0);
    if (file_ == nullptr) {
      const std::string why = zip_strerror(archive_);
      zip_close(archive_);
      throw InputError(Diagnostic{zip_path, 0, -1, "cannot read entry " + entry + ": " + why});
    }
  }
  ~ZipEntrySource() override {
    if (file_ != nullptr) zip_fclose(file_);
    if (archive_ != nullptr) zip_discard(archive_);
  }
  ZipEntrySource(const ZipEntrySource&) = delete;
  ZipEntrySource& operator=(const ZipEntrySource&) = delete;

  size_t read(char* buf, size_t n) override {
    const zip_int64_t got = zip_fread(file_, buf, n);
    if (got < 0) {
      // libzip reports corrupt deflate data and CRC mismatches here.
      throw InputError(Diagnostic{
          name_, 0, offset_, std::string("corrupt zip entry data: ") + zip_file_strerror(file_)});
    }
    offset_ += got;
    return static_cast<size_t>(got);
  }
  const std::string& name() const override { return name_; }
  int64_t offset() const override { return offset_; }

 private:
  zip_t* archive_ = nullptr;
  zip_file_t* file_ = nullptr;
  std::string name_;
  int64_t offset_ = 0;
};

}  // namespace

std::vector<std::string> zip_entry_names(const std::string& zip_path) {
  zip_t* archive = open_archive(zip_path);
  std::vector<std::string> names;
  const zip_int64_t n = zip_get_num_entries(archive, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    if (const char* nm = zip_get_name(archive, static_cast<zip_uint64_t>(i), 0))
      names.emplace_back(nm);
  }
  zip_discard(archive);
  return names;
}

std::unique_ptr<ByteSource> open_zip_entry(const std::string& zip_path, const std::string& entry) {
  return std::make_unique<ZipEntrySource>(zip_path, entry);
}

}  // namespace parkmap
