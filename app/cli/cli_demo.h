// `infosearch-cli demo`: a short headless run that shows the stack works and says what it does.
#pragma once

#include <QStringList>

namespace infosearch::app {

int runDemo(const QStringList& args);

}  // namespace infosearch::app
