#include "brace/io/nastran/control.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>

#include "brace/io/nastran/value.hpp"
#include "brace/core/text.hpp"
#include "io/detail/suggest.hpp"

namespace brace::io::nastran {

namespace {



// Splits "NAME rest" at the first character that is not a letter, digit or underscore.
std::pair<std::string, std::string_view> split_word(std::string_view s) {
  s = trim(s);
  std::size_t n = 0;
  while (n < s.size() && (std::isalnum(static_cast<unsigned char>(s[n])) || s[n] == '_')) ++n;
  return {to_upper(s.substr(0, n)), trim(s.substr(n))};
}

}  // namespace

const char* to_string(Solution s) noexcept {
  switch (s) {
    case Solution::kStatics:
      return "statics";
    case Solution::kNormalModes:
      return "normal modes";
    case Solution::kFlutter:
      return "flutter";
    case Solution::kStaticAeroelastic:
      return "static aeroelasticity";
    case Solution::kAeroelasticResponse:
      return "aeroelastic response";
    case Solution::kBladeFlutter:
      return "blade flutter";
    case Solution::kOptimization:
      return "design optimisation";
    case Solution::kUnknown:
      break;
  }
  return "unknown";
}

Solution ExecutiveControl::solution() const noexcept {
  if (app == "AERO") {
    if (sol_number == 9) return Solution::kBladeFlutter;
    if (sol_number == 10) return Solution::kFlutter;
    if (sol_number == 11) return Solution::kAeroelasticResponse;
    return Solution::kUnknown;
  }
  if (sol_number) {
    switch (*sol_number) {
      case 1:
      case 101:
        return Solution::kStatics;
      case 3:
      case 103:
        return Solution::kNormalModes;
      case 144:
        return Solution::kStaticAeroelastic;
      case 145:
        return Solution::kFlutter;
      case 146:
        return Solution::kAeroelasticResponse;
      case 200:
        return Solution::kOptimization;
      default:
        return Solution::kUnknown;
    }
  }
  if (sol == "SESTATIC" || sol == "STATICS") return Solution::kStatics;
  if (sol == "SEMODES" || sol == "MODES") return Solution::kNormalModes;
  if (sol == "SEFLUTTR" || sol == "FLUTTER") return Solution::kFlutter;
  if (sol == "AESTAT" || sol == "STATIC AEROELASTIC") return Solution::kStaticAeroelastic;
  if (sol == "SEAERO") return Solution::kAeroelasticResponse;
  if (sol == "DESOPT" || sol == "DESIGN") return Solution::kOptimization;
  return Solution::kUnknown;
}

ExecutiveControl parse_executive(const std::vector<ControlLine>& lines, const std::vector<std::string>& files,
                                 std::vector<InputError>& errors, std::vector<Note>& notes) {
  static const std::vector<std::string_view> kIgnored = {
      "DIAG",   "NASTRAN", "ECHOON", "ECHOOFF", "GEOMCHECK", "ASSIGN", "DBLOCATE", "INIT",   "DBSETDEL", "ACQUIRE",
      "CHKPNT", "RESTART", "LINK",   "UMERGE",  "EXPAND",    "CHECK",  "DBCLEAN",  "DBDICT", "DBDIR",    "MEMLIM"};
  static const std::vector<std::string_view> kKnown = {
      "ID",         "SOL",  "APP",     "TIME",   "CEND",    "ALTER",     "ENDALTER", "COMPILE",  "MALTER", "SUBDMAP",
      "ENDSUBDMAP", "DIAG", "NASTRAN", "ECHOON", "ECHOOFF", "GEOMCHECK", "ASSIGN",   "DBLOCATE", "INIT"};
  ExecutiveControl e;
  e.statements = lines;
  bool dmap = false;
  for (const ControlLine& line : lines) {
    const auto [word, rest] = split_word(line.text);
    if (dmap) {
      if (word == "ENDALTER" || word == "ENDSUBDMAP") {
        dmap = false;
      } else {
        e.dmap.push_back(line.text);
      }
      continue;
    }
    if (word == "ID") {
      e.id = std::string(rest);
    } else if (word == "SOL") {
      e.sol = to_upper(rest);
      if (auto [num, tail] = split_word(rest); !num.empty()) {
        if (auto v = parse_integer(num)) e.sol_number = *v;
      }
      if (e.sol.empty()) errors.emplace_back(locate(files, line.source, "SOL"), "SOL needs a solution (e.g. SOL 145)");
    } else if (word == "APP") {
      e.app = split_word(rest).first;
    } else if (word == "TIME") {
      const auto [num, tail] = split_word(rest);
      if (auto v = parse_integer(num))
        e.time = *v;
      else if (auto r = parse_real(num))
        e.time = *r;
    } else if (word == "ALTER" || word == "COMPILE" || word == "MALTER" || word == "SUBDMAP") {
      dmap = true;
      notes.push_back({line.source, "DMAP " + word + " block ignored: brace runs its own solution sequences"});
    } else if (word == "ENDALTER" || word == "ENDSUBDMAP") {
      // an ENDALTER without ALTER: harmless
    } else if (std::find(kIgnored.begin(), kIgnored.end(), word) != kIgnored.end()) {
      notes.push_back({line.source, "executive statement " + word + " ignored"});
    } else {
      std::string rule = "unknown executive control statement '" + word + "'";
      if (auto g = detail::closest_match(word, kKnown)) rule += " (did you mean " + *g + "?)";
      errors.emplace_back(locate(files, line.source, word), rule);
    }
  }
  return e;
}

namespace {

enum class Role { kAnalysis, kTitle, kOutput, kPrint, kSubcase, kSet };

struct CommandInfo {
  std::string_view name;
  Role role;
};

// Priority order matters for abbreviations: the first command a prefix matches wins.
constexpr CommandInfo kCommands[] = {
    {"SUBCASE", Role::kSubcase},
    {"SUBTITLE", Role::kTitle},
    {"TITLE", Role::kTitle},
    {"LABEL", Role::kTitle},
    {"SPC", Role::kAnalysis},
    {"MPC", Role::kAnalysis},
    {"METHOD", Role::kAnalysis},
    {"FMETHOD", Role::kAnalysis},
    {"CMETHOD", Role::kAnalysis},
    {"SDAMPING", Role::kAnalysis},
    {"SUPORT1", Role::kAnalysis},
    {"SUPORT", Role::kAnalysis},
    {"TRIM", Role::kAnalysis},
    {"GUST", Role::kAnalysis},
    {"FREQUENCY", Role::kAnalysis},
    {"DLOAD", Role::kAnalysis},
    {"TSTEP", Role::kAnalysis},
    {"RANDOM", Role::kAnalysis},
    {"LOAD", Role::kAnalysis},
    {"AECONFIG", Role::kAnalysis},
    {"AESYMXZ", Role::kAnalysis},
    {"AESYMXY", Role::kAnalysis},
    {"DESOBJ", Role::kAnalysis},
    {"DESSUB", Role::kAnalysis},
    {"DESGLB", Role::kAnalysis},
    {"ANALYSIS", Role::kAnalysis},
    {"DIVERG", Role::kAnalysis},
    {"STATSUB", Role::kAnalysis},
    {"K2GG", Role::kAnalysis},
    {"M2GG", Role::kAnalysis},
    {"B2GG", Role::kAnalysis},
    {"K2PP", Role::kAnalysis},
    {"M2PP", Role::kAnalysis},
    {"B2PP", Role::kAnalysis},
    {"TEMPERATURE", Role::kAnalysis},
    {"DEFORM", Role::kAnalysis},
    {"DISPLACEMENT", Role::kOutput},
    {"VECTOR", Role::kOutput},
    {"PRESSURE", Role::kOutput},
    {"SVECTOR", Role::kOutput},
    {"SDISPLACEMENT", Role::kOutput},
    {"STRESS", Role::kOutput},
    {"ELSTRESS", Role::kOutput},
    {"FORCE", Role::kOutput},
    {"ELFORCE", Role::kOutput},
    {"SPCFORCES", Role::kOutput},
    {"MPCFORCES", Role::kOutput},
    {"OLOAD", Role::kOutput},
    {"AEROF", Role::kOutput},
    {"APRES", Role::kOutput},
    {"VELOCITY", Role::kOutput},
    {"ACCELERATION", Role::kOutput},
    {"STRAIN", Role::kOutput},
    {"ESE", Role::kOutput},
    {"EKE", Role::kOutput},
    {"GPFORCE", Role::kOutput},
    {"GPSTRESS", Role::kOutput},
    {"MONITOR", Role::kOutput},
    {"SET", Role::kSet},
    {"ECHO", Role::kPrint},
    {"LINE", Role::kPrint},
    {"MAXLINES", Role::kPrint},
    {"SEALL", Role::kPrint},
    {"SUPER", Role::kPrint},
    {"SEMG", Role::kPrint},
    {"SEKR", Role::kPrint},
    {"SELG", Role::kPrint},
    {"SELR", Role::kPrint},
    {"SEMR", Role::kPrint},
    {"SEDR", Role::kPrint},
    {"PAGE", Role::kPrint},
    {"SKIP", Role::kPrint},
    {"MAXMIN", Role::kPrint},
    {"OUTPUT", Role::kPrint},
};

const CommandInfo* lookup(const std::string& word) {
  for (const CommandInfo& c : kCommands) {
    if (c.name == word) return &c;
  }
  if (word.size() >= 4) {
    for (const CommandInfo& c : kCommands) {
      if (c.name.size() > word.size() && c.name.substr(0, word.size()) == word) return &c;
    }
  }
  return nullptr;
}

const char* role_text(Role r) {
  switch (r) {
    case Role::kOutput:
      return "output request (brace writes its own results)";
    case Role::kSet:
      return "output set";
    default:
      return "print/superelement control";
  }
}

}  // namespace

CaseControl parse_case_control(const std::vector<ControlLine>& lines, const std::vector<std::string>& files,
                               std::vector<InputError>& errors, std::vector<Note>& notes) {
  CaseControl cc;
  Subcase* current = &cc.defaults;
  std::size_t package_note = static_cast<std::size_t>(-1);
  std::size_t package_lines = 0;
  std::string package;
  auto close_package = [&] {
    if (package_note < notes.size()) {
      notes[package_note].text = package + " package of " + std::to_string(package_lines) +
                                 " command(s) ignored: brace produces no NASTRAN plots";
    }
  };
  for (const ControlLine& line : lines) {
    const auto [word, rest_view] = split_word(line.text);
    std::string_view rest = rest_view;
    if (word == "OUTPUT" && !rest.empty() && rest.front() == '(') {
      close_package();
      const auto close = rest.find(')');
      package = "OUTPUT(" + to_upper(trim(rest.substr(1, close == std::string_view::npos ? rest.npos : close - 1))) + ")";
      notes.push_back({line.source, package});
      package_note = notes.size() - 1;
      package_lines = 0;
      continue;
    }
    if (package_note < notes.size()) {
      ++package_lines;  // everything after OUTPUT(PLOT|XYOUT) belongs to the plot package
      continue;
    }
    if (word.empty()) {
      errors.emplace_back(locate(files, line.source), "cannot read case control command '" + line.text + "'");
      continue;
    }
    const CommandInfo* info = lookup(word);
    if (info == nullptr) {
      std::vector<std::string_view> names;
      for (const CommandInfo& c : kCommands) names.push_back(c.name);
      std::string rule = "unknown case control command '" + word + "'";
      if (auto g = detail::closest_match(word, names)) rule += " (did you mean " + *g + "?)";
      errors.emplace_back(locate(files, line.source, word), rule);
      continue;
    }
    CaseCommand cmd;
    cmd.name = std::string(info->name);
    cmd.source = line.source;
    if (!rest.empty() && rest.front() == '(') {
      const auto close = rest.find(')');
      if (close == std::string_view::npos) {
        errors.emplace_back(locate(files, line.source, cmd.name), "unclosed '(' in the options of " + cmd.name);
        continue;
      }
      cmd.options = to_upper(trim(rest.substr(1, close - 1)));
      rest = trim(rest.substr(close + 1));
    }
    if (info->role == Role::kSet) {
      cmd.value = std::string(rest);  // "1 = 1, 2 THRU 5"
    } else if (!rest.empty() && rest.front() == '=') {
      cmd.value = std::string(trim(rest.substr(1)));
    } else {
      cmd.value = std::string(rest);
    }
    switch (info->role) {
      case Role::kSubcase: {
        const auto id = parse_integer(trim(cmd.value));
        if (!id || *id <= 0) {
          errors.emplace_back(locate(files, line.source, "SUBCASE"),
                              "SUBCASE needs a positive integer id, got '" + cmd.value + "'");
          continue;
        }
        for (const Subcase& s : cc.subcases) {
          if (s.id == *id)
            errors.emplace_back(locate(files, line.source, "SUBCASE"),
                                "SUBCASE " + std::to_string(*id) + " given twice");
        }
        if (!cc.subcases.empty() && *id < cc.subcases.back().id) {
          errors.emplace_back(locate(files, line.source, "SUBCASE"), "SUBCASE ids must increase");
        }
        cc.subcases.push_back(Subcase{*id, {}, line.source});
        current = &cc.subcases.back();
        break;
      }
      case Role::kAnalysis:
      case Role::kTitle: {
        auto [it, inserted] = current->commands.try_emplace(cmd.name, cmd);
        if (!inserted) {
          if (info->role == Role::kTitle) {
            it->second = cmd;
          } else {
            errors.emplace_back(locate(files, line.source, cmd.name),
                                cmd.name + " given twice in " +
                                    (current->id == 0 ? std::string("the case control defaults")
                                                      : "SUBCASE " + std::to_string(current->id)) +
                                    " (first at line " + std::to_string(it->second.source.line) + ")");
          }
        }
        break;
      }
      default:
        notes.push_back({line.source, "case control " + cmd.name +
                                          (cmd.options.empty() ? "" : "(" + cmd.options + ")") +
                                          " ignored: " + role_text(info->role)});
        cc.ignored.push_back(std::move(cmd));
        break;
    }
  }
  close_package();
  return cc;
}

const CaseCommand* CaseControl::find(int subcase_id, const std::string& name) const {
  for (const Subcase& s : subcases) {
    if (s.id != subcase_id) continue;
    if (auto it = s.commands.find(name); it != s.commands.end()) return &it->second;
  }
  if (auto it = defaults.commands.find(name); it != defaults.commands.end()) return &it->second;
  return nullptr;
}

std::optional<int> CaseControl::integer(int subcase_id, const std::string& name,
                                        const std::vector<std::string>& files) const {
  const CaseCommand* c = find(subcase_id, name);
  if (c == nullptr) return std::nullopt;
  if (auto v = parse_integer(std::string(trim(c->value)))) return v;
  throw InputError(locate(files, c->source, name), name + " expects a set id (an integer), got '" + c->value + "'");
}

std::vector<int> CaseControl::subcase_ids() const {
  if (subcases.empty()) return {1};
  std::vector<int> ids;
  for (const Subcase& s : subcases) ids.push_back(s.id);
  return ids;
}

}  // namespace brace::io::nastran
