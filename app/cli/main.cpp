// infosearch-cli: the headless command line of Informed Search Studio.
#include "cli_demo.h"

#include <QCoreApplication>
#include <QTextStream>

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("infosearch-cli");
  QCoreApplication::setApplicationVersion(INFOSEARCH_VERSION);
  const QStringList args = QCoreApplication::arguments();
  const QString verb = args.size() > 1 ? args.at(1) : QString();
  if (verb == "demo") return infosearch::app::runDemo(args.mid(2));
  QTextStream(stderr) << "usage: infosearch-cli demo [--resources DIR]\n";
  return 2;
}
