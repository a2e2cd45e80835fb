// A QCommandLineParser for one verb: `infosearch-cli <verb> --help` describes the verb, and parse errors become
// UsageError (exit status 2) with Qt's one-line reason.
#pragma once

#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <optional>

namespace infosearch::app {

class VerbParser {
public:
  VerbParser(const QString& verb, const QString& description, const QString& positionalSyntax = {});

  QCommandLineParser& parser() { return m_parser; }
  void addValue(const QString& name, const QString& description, const QString& valueName,
                const QString& defaultValue = {});
  void addFlag(const QString& name, const QString& description);

  // Parses; prints help and returns false on --help (the verb should then return 0). Throws UsageError.
  bool parse(const QStringList& args);

  bool isSet(const QString& name) const { return m_parser.isSet(name); }
  QString value(const QString& name) const { return m_parser.value(name); }
  QStringList values(const QString& name) const { return m_parser.values(name); }  // a repeated option
  QStringList positionals() const { return m_parser.positionalArguments(); }

  // Typed getters: throw UsageError naming the option and the bad value.
  QString requiredValue(const QString& name) const;
  double doubleValue(const QString& name) const;
  long long integerValue(const QString& name, long long min) const;
  std::optional<double> optionalDouble(const QString& name) const;
  std::optional<long long> optionalInteger(const QString& name, long long min) const;
  QString singlePositional(const QString& what) const;

private:
  QString m_verb;
  QCommandLineParser m_parser;
  bool m_takesPositionals = false;
};

// "1.5,-2,3" → {1.5, -2, 3}; throws UsageError naming `what`.
std::vector<double> parseNumberList(const QString& text, const QString& what);

}  // namespace infosearch::app
