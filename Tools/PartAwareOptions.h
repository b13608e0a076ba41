// The command-line options of the `partaware` tool: one table per command that both parses the
// arguments and prints `--help`, so the two cannot drift. Every flag name has one type and one
// meaning in all commands (Flags() in PartAwareOptions.cxx); a command's table gives each of its
// flags a default (read from a default-constructed filter or core parameter struct, so each
// number exists once), a range and a line of help.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace partaware
{
namespace tool
{

/// A usage error: printed with the command's help hint, exit code 2.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// What a flag's value is. Checked while parsing, so a bad value is a usage error before any
/// work.
enum class ValueType
{
  None,        ///< a switch without a value
  Integer,     ///< a whole number within [low, high]
  Number,      ///< a finite number within [low, high]
  Text,        ///< any text
  Path,        ///< a file or folder name
  PathList,    ///< F[,F...]
  Choice,      ///< one of the row's choices
  IntegerList, ///< I[,I...]
  Point,       ///< X,Y,Z
  Size,        ///< WxH, each side within [low, high] pixels
  Weights      ///< A,B,C,D
};

/// One row of a command's table.
struct Option
{
  std::string name; ///< without the leading "--"
  std::string help;
  std::string defaultValue; ///< as it would be typed; "" = none
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;
};

/// A row for `name` (its type comes from the flag registry; an unknown name is a programming
/// error, std::logic_error).
Option Flag(const std::string& name, const std::string& help, const std::string& defaultValue = "");
/// A row with a range.
Option Ranged(const std::string& name, const std::string& help, double defaultValue, double low,
  double high);
/// A row with choices; the default must be one of them.
Option Choice(const std::string& name, const std::string& help, const std::string& defaultValue,
  const std::vector<std::string>& choices);

/// The table of one command and, after Parse(), the values given.
class Options
{
public:
  /// `usage`: the "Usage: ..." line without options; `description`: the paragraph(s) under it.
  Options(std::string usage, std::string description);

  /// Appends a row (under `group`, a heading of the help; "" continues the current group).
  Options& Add(const Option& option, const std::string& group = "");
  /// Text printed after the option list (outputs, exit status).
  Options& Epilogue(const std::string& text);

  /// The --help text, generated from the rows.
  std::string Help() const;

  /// Parses the arguments after the command name, argv[2..argc): positional arguments and
  /// --name value / --name=value options. A value may start with '-' (negative numbers,
  /// "--source-near -1,0,0"). Throws UsageError for an unknown option, a missing value or a
  /// value of the wrong type or out of range, and UsageError(`positionalError`) unless there are
  /// `low`..`high` positional arguments. With --help it prints Help() and returns false (the
  /// command then ends with exit status 0).
  bool Parse(int argc, char** argv, std::size_t low, std::size_t high,
    const std::string& positionalError);

  const std::vector<std::string>& Positional() const { return this->Free; }
  /// True when the table has a row for the option.
  bool Accepts(const std::string& name) const;
  /// True when the option was given on the command line.
  bool Has(const std::string& name) const;
  /// The value given, else the row's default (an option without a default must be given:
  /// UsageError otherwise).
  std::string Text(const std::string& name) const;
  int Integer(const std::string& name) const;
  double Number(const std::string& name) const;
  std::vector<int> IntegerList(const std::string& name) const;
  std::vector<std::string> PathList(const std::string& name) const;
  std::array<double, 3> Point(const std::string& name) const;
  std::array<int, 2> Size(const std::string& name) const;
  std::array<double, 4> Weights(const std::string& name) const;

private:
  const Option& Row(const std::string& name) const;
  void Check(const Option& row, const std::string& value) const;

  std::string Usage;
  std::string Description;
  std::string Tail;
  std::vector<std::pair<std::string, Option>> Rows; ///< (group, row) in help order
  std::vector<std::string> Free;
  std::map<std::string, std::string> Given;
};

/// Every flag name of the tool, for tests of the help and docs: name -> its value's placeholder
/// ("" for a switch).
std::map<std::string, std::string> AllFlags();

} // namespace tool
} // namespace partaware
