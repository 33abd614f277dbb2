// parkmap-studio placeholder: replaced by the studio work.
#include <QApplication>
#include <QLabel>

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QLabel label("parkmap-studio");
  label.show();
  return app.exec();
}
