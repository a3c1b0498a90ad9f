// flowlens: the FlowLens workstation. `flowlens [DIR]` opens a DICOM folder or an exported
// study; F5 runs it.

#include <QApplication>
#include <clocale>

#include "MainWindow.h"
#include "View3D.h"

int main(int argc, char** argv) {
  flowlens::workstation::View3D::requestOpenGlFormat();
  QApplication app(argc, argv);
  // QApplication takes the user's locale for the C library too; the modules write and read
  // numbers in files (JSON, CSV, SVG) with a decimal point whatever the desktop's language.
  std::setlocale(LC_NUMERIC, "C");
  QApplication::setOrganizationName("FlowLens");
  QApplication::setApplicationName("flowlens");
  QApplication::setApplicationVersion(FLOWLENS_VERSION);
  flowlens::workstation::MainWindow window;
  window.resize(1280, 800);
  window.show();
  const QStringList args = QApplication::arguments();
  if (args.size() > 1) window.openCase(args.at(1));
  return QApplication::exec();
}
