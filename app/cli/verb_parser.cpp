#include "verb_parser.h"

#include "cli_error.h"

#include <QTextStream>

#include <cmath>

namespace infosearch::app {

VerbParser::VerbParser(const QString& verb, const QString& description, const QString& positionalSyntax)
    : m_verb(verb) {
  m_parser.setApplicationDescription(description);
  m_parser.addHelpOption();
  m_takesPositionals = !positionalSyntax.isEmpty();
  if (m_takesPositionals) m_parser.addPositionalArgument(positionalSyntax, description, positionalSyntax);
}

void VerbParser::addValue(const QString& name, const QString& description, const QString& valueName,
                          const QString& defaultValue) {
  m_parser.addOption(QCommandLineOption(name, description, valueName, defaultValue));
}

void VerbParser::addFlag(const QString& name, const QString& description) {
  m_parser.addOption(QCommandLineOption(name, description));
}

bool VerbParser::parse(const QStringList& args) {
  QStringList full = args;
  full.prepend("infosearch-cli " + m_verb);
  if (!m_parser.parse(full)) throw UsageError(m_parser.errorText().toStdString());
  if (m_parser.isSet("help")) {
    QTextStream(stdout) << m_parser.helpText();
    return false;
  }
  if (!m_takesPositionals && !m_parser.positionalArguments().isEmpty()) {
    throw UsageError("unexpected argument '" + m_parser.positionalArguments().front().toStdString() + "'");
  }
  return true;
}

QString VerbParser::requiredValue(const QString& name) const {
  if (m_parser.value(name).isEmpty()) {  // a default value counts as given
    throw UsageError("--" + name.toStdString() + " is required");
  }
  return m_parser.value(name);
}

double VerbParser::doubleValue(const QString& name) const {
  const QString text = requiredValue(name);
  bool ok = false;
  const double value = text.toDouble(&ok);
  if (!ok || !std::isfinite(value)) {
    throw UsageError("--" + name.toStdString() + " expects a number, got '" +
                     text.toStdString() + "'");
  }
  return value;
}

long long VerbParser::integerValue(const QString& name, long long min) const {
  const QString text = requiredValue(name);
  bool ok = false;
  const long long value = text.toLongLong(&ok);
  if (!ok || value < min) {
    throw UsageError("--" + name.toStdString() + " expects an integer >= " +
                     std::to_string(min) + ", got '" + text.toStdString() + "'");
  }
  return value;
}

std::optional<double> VerbParser::optionalDouble(const QString& name) const {
  if (!m_parser.isSet(name)) return std::nullopt;
  return doubleValue(name);
}

std::optional<long long> VerbParser::optionalInteger(const QString& name, long long min) const {
  if (!m_parser.isSet(name)) return std::nullopt;
  return integerValue(name, min);
}

QString VerbParser::singlePositional(const QString& what) const {
  const QStringList args = m_parser.positionalArguments();
  if (args.size() != 1) {
    throw UsageError("expects exactly one " + what.toStdString() + " (got " +
                     std::to_string(args.size()) + "); see --help");
  }
  return args.front();
}

std::vector<double> parseNumberList(const QString& text, const QString& what) {
  // A long input (a stray 10 MB line) is echoed only in part, so the error stays one readable line.
  constexpr qsizetype kEchoed = 80;
  const QString echoed = text.size() <= kEchoed
                             ? text
                             : text.left(kEchoed) + QString("... (%1 characters)").arg(text.size());
  std::vector<double> out;
  for (const QString& part : text.split(',')) {
    bool ok = false;
    const double value = part.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value)) {
      throw UsageError(what.toStdString() + ": expected comma-separated numbers, got '" + echoed.toStdString() + "'");
    }
    out.push_back(value);
  }
  return out;
}

}  // namespace infosearch::app
