// parkmap-studio: watch and tune vehicle detection and FastSLAM on a log or a live scanner.
#include <QApplication>
#include <QDir>
#include <iostream>

#include "app/studio/studio_app.h"
#include "app/studio/studio_options.h"
#include "widgets/vtk_view.h"

int main(int argc, char** argv) {
  using namespace parkmap::studio;
  // Parse first: --help, --version and usage errors need no display.
  const ParsedOptions parsed =
      parse_studio_options(std::vector<std::string>(argv + 1, argv + argc));
  if (!parsed.error.empty()) {
    std::cerr << "parkmap-studio: " << parsed.error << "\n" << studio_usage();
    return kExitUsage;
  }
  if (parsed.options.help) {
    std::cout << studio_usage();
    return kExitOk;
  }
  if (parsed.options.version) {
    std::cout << "parkmap-studio " << PARKMAP_VERSION << "\n";
    return kExitOk;
  }
  parkmap::VtkView::install_default_surface_format();  // before QApplication (PLATFORM.md)
  QApplication app(argc, argv);
  QApplication::setOrganizationName("parkmap");
  QApplication::setApplicationName("parkmap-studio");
  QApplication::setApplicationVersion(PARKMAP_VERSION);
  return run_studio(parsed.options, QCoreApplication::applicationDirPath().toStdString());
}
