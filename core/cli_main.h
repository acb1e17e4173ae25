// The shared CLI of every wedgebake tool (gltfpack's conventions, docs/architecture.md):
// parsing with CLI11, the common flags (--version, -q, --mkdir), validators that give
// each kind of bad argument its exit code, "did you mean" for typos, all-or-nothing
// outputs, and the mapping of errors to exit codes (errors.h):
//   0 ok, 1 usage, 2 bad input, 3 verification failed, 4 output error,
//   5 graphics unavailable (EGL, GLFW, shaders), 6 internal error (anything unexpected).
// Header-only, so only the executables that include it depend on CLI11.
#pragma once

#include <cxxabi.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/file_io.h"
#include "core/finite_number.h"
#include "core/output_paths.h"
#include "core/progress.h"
#include "core/suggest.h"
#include "core/temporary_files.h"

namespace wedge {

/// The process-wide settings of the common flags, read off the command line before
/// parsing (so validators of output paths can honour --mkdir wherever it stands).
struct CliSettings {
  bool quiet = false;  ///< -q, --quiet: nothing but errors
  bool mkdir = false;  ///< --mkdir: create missing output folders, parents included
};

/// The settings of this process's command line.
inline CliSettings& cli_settings() {
  static CliSettings settings;
  return settings;
}

/// Adds the flags every tool has: --version ("wedgebake TOOL VERSION"), -q and --mkdir,
/// accepted before or after the subcommand.
inline void add_common_flags(CLI::App& app, const std::string& tool, const std::string& version) {
  app.set_version_flag("--version", "wedgebake " + tool + " " + version);
  // run_cli reads both off the command line before parsing, so they hold wherever they
  // stand; binding them here gives them help text.
  app.add_flag("-q,--quiet", cli_settings().quiet, "print nothing but errors");
  app.add_flag("--mkdir", cli_settings().mkdir,
               "create missing output folders, parents included (without it, only a folder "
               "whose parent exists is created)");
  app.fallthrough();
}

/// An input file argument: missing or a folder is bad input (exit 2), not a usage error.
inline CLI::Validator input_file() {
  return CLI::Validator(
      [](std::string& path) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
        if (std::filesystem::is_directory(path, ec))
          throw InputError(path + ": is a folder, not a file");
        return std::string();
      },
      "FILE");
}

/// A number option that must be finite and pass `accepts`, which `wanted` describes
/// ("positive"). CLI11's own numeric checks compare, and NaN fails no comparison, so they
/// let `--leaf nan` through. A usage error (exit 1) naming the value otherwise.
inline CLI::Validator finite_number_that(std::function<bool(double)> accepts, std::string wanted) {
  return CLI::Validator(
      [accepts, wanted](std::string& text) {
        const std::optional<double> value = finite_number(text);
        if (!value) return "'" + text + "' is not a finite number";
        if (!accepts(*value)) return "'" + text + "' is not " + wanted;
        return std::string();
      },
      "FINITE");
}

/// A finite number > 0.
inline CLI::Validator finite_positive() {
  return finite_number_that([](double v) { return v > 0; }, "positive");
}

/// A finite number >= 0.
inline CLI::Validator finite_non_negative() {
  return finite_number_that([](double v) { return v >= 0; }, "zero or more");
}

/// A finite number in [low, high].
inline CLI::Validator finite_within(double low, double high) {
  std::ostringstream range;
  range << "in [" << low << ", " << high << "]";
  return finite_number_that([low, high](double v) { return v >= low && v <= high; }, range.str());
}

/// An input folder argument: missing or not a folder is bad input (exit 2).
inline CLI::Validator input_folder() {
  return CLI::Validator(
      [](std::string& path) {
        std::error_code ec;
        if (!std::filesystem::is_directory(path, ec)) throw InputError(path + ": no such folder");
        return std::string();
      },
      "DIR");
}

/// A file output of one of `extensions` (".exr"): another extension is a usage error;
/// a folder that may not be created is an output error (output_paths.h).
inline CLI::Validator output_file(std::vector<std::string> extensions, std::string option) {
  return CLI::Validator(
      [extensions, option](std::string& path) {
        check_output_file(path, extensions, option, cli_settings().mkdir);
        return std::string();
      },
      "FILE");
}

/// A folder output (output_paths.h).
inline CLI::Validator output_folder(std::string option) {
  return CLI::Validator(
      [option](std::string& path) {
        check_output_folder(path, option, cli_settings().mkdir);
        return std::string();
      },
      "DIR");
}

/// The finite numbers of a comma-separated flag value ("0.5,4,0.5,0.3"), given for
/// `option` ("--light"). Throws UsageError naming the flag and the field that is not one.
inline std::vector<double> comma_separated_numbers(const std::string& text,
                                                   const std::string& option) {
  std::vector<double> values;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find(',', start), text.size());
    const std::string field = text.substr(start, end - start);
    const std::optional<double> value = finite_number(field);
    if (!value) throw UsageError(option + " " + text + ": '" + field + "' is not a number");
    values.push_back(*value);
    start = end + 1;
  }
  return values;
}

namespace detail {

inline const CLI::Option* find_option(const CLI::App* app, const std::string& name) {
  for (; app != nullptr; app = app->get_parent())
    for (const CLI::Option* option : app->get_options())
      if (!option->get_positional() && option->check_name(name)) return option;
  return nullptr;
}

inline std::vector<std::string> option_names(const CLI::App* app) {
  std::vector<std::string> names;
  for (; app != nullptr; app = app->get_parent()) {
    for (const CLI::Option* option : app->get_options()) {
      for (const std::string& l : option->get_lnames()) names.push_back("--" + l);
      for (const std::string& s : option->get_snames()) names.push_back("-" + s);
    }
  }
  return names;
}

inline bool has_positionals(const CLI::App* app) {
  for (const CLI::Option* option : app->get_options())
    if (option->get_positional()) return true;
  return false;
}

/// "usage: TOOL SUB COMMAND [OPTIONS] (commands: a, b)" for the deepest (sub)command the
/// parser reached when it has subcommands of its own, else "usage: TOOL SUB [OPTIONS] ...":
/// the line a refused command line ends with.
inline std::string usage_line(const CLI::App& app, const char* tool) {
  std::string path = tool;
  const CLI::App* current = &app;
  while (!current->get_subcommands().empty()) {
    current = current->get_subcommands().front();
    path += " " + current->get_name();
  }
  std::string commands;
  for (const CLI::App* sub : current->get_subcommands([](const CLI::App*) { return true; }))
    commands += (commands.empty() ? "" : ", ") + sub->get_name();
  if (commands.empty()) return "usage: " + path + " [OPTIONS] ...";
  return "usage: " + path + " COMMAND [OPTIONS] (commands: " + commands + ")";
}

}  // namespace detail

/// A hint for a command line CLI11 refused: "did you mean ..." for the first unknown
/// subcommand or flag, walking the words as the parser does. Empty when none is found.
/// With `flags_only`, unknown subcommands are not looked for, and any unknown flag gets a
/// message (with a suggestion when one is near).
inline std::string typo_hint(const CLI::App& app, int argc, char** argv, bool flags_only = false) {
  const CLI::App* current = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;
    if (word.size() > 1 && word[0] == '-') {
      const std::string name = word.substr(0, word.find('='));
      const CLI::Option* option = detail::find_option(current, name);
      if (option == nullptr) {
        const std::string near = nearest_word(name, detail::option_names(current));
        if (!near.empty()) return "unknown flag '" + name + "'; did you mean '" + near + "'?";
        return flags_only ? "unknown flag '" + name + "'" : "";
      }
      if (option->get_items_expected_max() > 0 && word.find('=') == std::string::npos) ++i;
      continue;
    }
    const auto subcommands = current->get_subcommands([](const CLI::App*) { return true; });
    if (subcommands.empty()) continue;
    const CLI::App* next = nullptr;
    std::vector<std::string> names;
    for (const CLI::App* sub : subcommands) {
      names.push_back(sub->get_name());
      if (sub->check_name(word)) next = sub;
    }
    if (next != nullptr) {
      current = next;
      continue;
    }
    if (detail::has_positionals(current)) continue;
    if (flags_only) return "";  // a mistyped subcommand: the flags after it are unknowable
    const std::string near = nearest_word(word, names);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    return "unknown command '" + word + "'; " +
           (near.empty() ? "expected one of " + list : "did you mean '" + near + "'?");
  }
  return "";
}

namespace detail {

/// The name of the exception being handled, demangled ("std::out_of_range"), or "an
/// exception of unknown type" outside a handler.
inline std::string current_exception_type() {
  const std::type_info* type = abi::__cxa_current_exception_type();
  if (type == nullptr) return "an exception of unknown type";
  int status = 0;
  char* name = abi::__cxa_demangle(type->name(), nullptr, nullptr, &status);
  std::string readable = status == 0 && name != nullptr ? name : type->name();
  std::free(name);
  return readable;
}

/// The command line's tool and the subcommands it ran, as the user typed them
/// ("meshprep build").
inline std::string command_path(const CLI::App& app, const char* tool) {
  std::string path = tool;
  for (const CLI::App* sub = &app;;) {
    const std::vector<CLI::App*> parsed = sub->get_subcommands();
    if (parsed.empty()) break;
    sub = parsed.front();
    path += " " + sub->get_name();
  }
  return path;
}

/// Reports an exception that no wedgebake error type names, a fault of the tool rather
/// than of its input or outputs, as "TOOL: internal error: ..." with its type and the
/// command it came from, and returns exit code 6.
inline int internal_error(const CLI::App& app, const char* tool, const char* what) {
  std::fprintf(stderr,
               "%s: internal error: %s (%s, thrown in '%s'); please report it with the "
               "command line and its inputs\n",
               tool, what, current_exception_type().c_str(), command_path(app, tool).c_str());
  return static_cast<int>(ExitCode::internal_error);
}

}  // namespace detail

/// Parses `argv` into `app` (whose subcommands do the work in their callbacks) and returns
/// the process exit code. Every output of the run is staged and written only when the
/// run succeeds, or when it ends in a VerificationError (whose reports are the result);
/// any other error leaves no new file. Help and version print as CLI11 prints them; a
/// parse error is a usage error (1) with a "did you mean" where one is near; a WedgeError
/// returns its own code with its message as "TOOL: error: ..."; a filesystem error is an
/// output error (4), with the paths it names; anything else is an internal error (6),
/// reported with its type and the command it came from.
inline int run_cli(CLI::App& app, int argc, char** argv, const char* tool) {
  remove_temporaries_on_signals();
  CliSettings& settings = cli_settings();
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;
    settings.quiet = settings.quiet || word == "-q" || word == "--quiet";
    settings.mkdir = settings.mkdir || word == "--mkdir";
  }
  if (settings.quiet) {
    Progress::silence();
    if (std::freopen("/dev/null", "w", stdout) == nullptr) return int(ExitCode::output_error);
  }
  auto fail = [&](const WedgeError& error) {
    std::fprintf(stderr, "%s: error: %s\n", tool, error.what());
    return static_cast<int>(error.code());
  };
  OutputTransaction outputs;
  try {
    // Unknown flags first: otherwise a validator may refuse the flag's value, taken for
    // an input file, before the parser gets to the flag itself.
    const std::string unknown_flag = typo_hint(app, argc, argv, true);
    if (!unknown_flag.empty()) {
      std::fprintf(stderr, "%s: error: %s\nRun with --help for more information.\n", tool,
                   unknown_flag.c_str());
      return static_cast<int>(ExitCode::usage);
    }
    try {
      app.parse(argc, argv);
    } catch (const VerificationError& error) {
      outputs.commit();
      return fail(error);
    }
    outputs.commit();
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    const std::string hint = typo_hint(app, argc, argv);
    std::fprintf(stderr, "%s: error: %s\n%s\nRun with --help for more information.\n", tool,
                 hint.empty() ? error.what() : hint.c_str(), detail::usage_line(app, tool).c_str());
    return static_cast<int>(ExitCode::usage);
  } catch (const WedgeError& error) {
    return fail(error);
  } catch (const std::filesystem::filesystem_error& error) {
    std::fprintf(stderr, "%s: error: %s\n", tool, error.what());
    return static_cast<int>(ExitCode::output_error);
  } catch (const std::bad_alloc&) {
    return detail::internal_error(app, tool, "out of memory");
  } catch (const std::exception& error) {
    return detail::internal_error(app, tool, error.what());
  } catch (...) {
    return detail::internal_error(app, tool, "an exception that is not a std::exception");
  }
  return static_cast<int>(ExitCode::ok);
}

}  // namespace wedge
