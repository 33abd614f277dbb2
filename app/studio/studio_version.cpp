// Placeholder translation unit so parkmap_app_qt has a source until the studio lands.
namespace parkmap::studio {
const char* studio_version() { return PARKMAP_VERSION; }
}  // namespace parkmap::studio
