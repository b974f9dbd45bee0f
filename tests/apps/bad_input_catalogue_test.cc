// A data-driven catalogue of bad inputs to the `workcell` command (tests/apps/bad_inputs/
// catalogue.txt): each record writes its files into a fresh folder, runs the command from the
// source directory under `timeout`, and checks the exit code and that every `expect:` string is
// in stderr. One test per record, named by its `case:`.
//
// Record format (lines starting with '#' outside a file body are comments):
//   case: NAME            letters, digits and '_' (the test's name)
//   file: NAME            a file in the case's folder (NAME may hold '/'); its content follows
//   <<<                   between a line "<<<" and a line ">>>", verbatim; "\x1a"-style escapes
//   ...                   are decoded in the body of a `binary:` file (use `binary:` for `file:`)
//   >>>
//   dir: NAME             an empty folder in the case's folder
//   link: NAME -> TARGET  a symbolic link NAME in the case's folder to TARGET (as written)
//   setup: ARGS           `workcell ARGS` run before `run:`, which must exit 0 (any number)
//   copy: FROM -> TO      after the setups, the case's file FROM copied over TO
//   replace: NAME: A => B after the setups (and copies), every A in the case's file NAME
//                         becomes B (A must occur)
//   run: ARGS             `workcell ARGS`; {NAME} is replaced by the path of the case's file or
//                         folder NAME, {dir} by the case's folder, {src} by the source directory
//                         ({dir} and {src} are replaced in file bodies too)
//   exit: N               the expected exit code
//   expect: TEXT          a string stderr must contain ({NAME} replaced as in run:)
//   output: TEXT          a string stdout must contain ({NAME} replaced as in run:)
//   lines: N              stderr holds exactly N lines
//   exists: NAME          after the run, the case's folder holds NAME (not followed if a link)
//   absent: NAME          after the run, it does not
//   contains: NAME: TEXT  after the run, the case's file NAME holds TEXT (its bytes, a binary
//                         file's too)
//   timeout: S            seconds before the run is stopped (default 60; exit 124 then)
//   known: WHY            today's behaviour is wrong (a bug): the test fails with this label
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace workcell {
namespace {

namespace fs = std::filesystem;

struct CatalogueFile {
  std::string name;
  std::string content;
  bool directory = false;
};

// A text replacement in one of the case's files, after its setup runs.
struct CatalogueReplace {
  std::string file, from, to;
};

struct CatalogueCase {
  std::string name;
  int line = 0;  // of its "case:" line in the catalogue
  std::vector<CatalogueFile> files;
  std::vector<std::pair<std::string, std::string>> links;  // name, target
  std::vector<std::string> setups;
  std::vector<CatalogueReplace> replaces;
  std::vector<std::string> exists, absent;
  std::vector<std::pair<std::string, std::string>> copies, contains;  // from/to, file/text
  int lines = -1;                                                     // of stderr; -1: any number
  std::string run;
  int exit_code = -1;
  int timeout = 60;  // seconds
  std::vector<std::string> expects, outputs;
  std::string known;
  std::string parse_error;  // a malformed record: the test fails with this
  bool bad_name = false;    // not usable as a test name
};

// GoogleTest names a failing case by this, not by a dump of its bytes.
void PrintTo(const CatalogueCase& c, std::ostream* os) { *os << c.name; }

const char* const kCatalogue = WORKCELL_SOURCE_DIR "/tests/apps/bad_inputs/catalogue.txt";

std::string Decode(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 3 < text.size() && text[i + 1] == 'x') {
      out += static_cast<char>(std::stoi(text.substr(i + 2, 2), nullptr, 16));
      i += 3;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::vector<CatalogueCase> LoadCatalogue() {
  std::vector<CatalogueCase> cases;
  std::ifstream in(kCatalogue);
  if (!in) {
    CatalogueCase missing;
    missing.name = "catalogue_missing";
    missing.parse_error = std::string("cannot open ") + kCatalogue;
    return {missing};
  }
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& what) {
    if (cases.empty()) cases.emplace_back().name = "catalogue_header";
    if (cases.back().parse_error.empty()) {
      cases.back().parse_error = "catalogue line " + std::to_string(number) + ": " + what;
    }
  };
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) {
      fail("expected 'key: value', found '" + line + "'");
      continue;
    }
    const std::string key = line.substr(0, colon);
    std::string value = line.substr(colon + 1);
    if (!value.empty() && value[0] == ' ') value.erase(0, 1);
    if (key == "case") {
      CatalogueCase c;
      c.name = value;
      c.line = number;
      bool ok = !value.empty();
      for (char ch : value) ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
      for (const CatalogueCase& other : cases) ok = ok && other.name != value;
      c.bad_name = !ok;
      cases.push_back(c);
      if (!ok) fail("case name '" + value + "' is empty, not [A-Za-z0-9_] or repeated");
      continue;
    }
    if (cases.empty()) {
      fail("'" + key + ":' before the first 'case:'");
      continue;
    }
    CatalogueCase& c = cases.back();
    if (key == "file" || key == "binary") {
      std::string body;
      if (!std::getline(in, line) || line != "<<<") {
        ++number;
        fail("expected '<<<' after 'file: " + value + "'");
        continue;
      }
      ++number;
      bool closed = false;
      bool first = true;
      while (std::getline(in, line)) {
        ++number;
        if (line == ">>>") {
          closed = true;
          break;
        }
        if (!first) body += '\n';
        body += line;
        first = false;
      }
      if (!first) body += '\n';
      if (!closed) fail("file '" + value + "' has no closing '>>>'");
      c.files.push_back({value, key == "binary" ? Decode(body) : body, false});
    } else if (key == "dir") {
      c.files.push_back({value, "", true});
    } else if (key == "link") {
      const std::size_t arrow = value.find(" -> ");
      if (arrow == std::string::npos) {
        fail("expected 'link: NAME -> TARGET', found '" + value + "'");
        continue;
      }
      c.links.emplace_back(value.substr(0, arrow), value.substr(arrow + 4));
    } else if (key == "copy") {
      const std::size_t arrow = value.find(" -> ");
      if (arrow == std::string::npos) {
        fail("expected 'copy: FROM -> TO', found '" + value + "'");
        continue;
      }
      c.copies.emplace_back(value.substr(0, arrow), value.substr(arrow + 4));
    } else if (key == "contains") {
      const std::size_t colon2 = value.find(": ");
      if (colon2 == std::string::npos) {
        fail("expected 'contains: NAME: TEXT', found '" + value + "'");
        continue;
      }
      c.contains.emplace_back(value.substr(0, colon2), value.substr(colon2 + 2));
    } else if (key == "setup") {
      c.setups.push_back(value);
    } else if (key == "replace") {
      const std::size_t colon2 = value.find(": "), arrow = value.find(" => ");
      if (colon2 == std::string::npos || arrow == std::string::npos || arrow < colon2) {
        fail("expected 'replace: NAME: A => B', found '" + value + "'");
        continue;
      }
      c.replaces.push_back({value.substr(0, colon2), value.substr(colon2 + 2, arrow - colon2 - 2),
                            value.substr(arrow + 4)});
    } else if (key == "output") {
      c.outputs.push_back(value);
    } else if (key == "lines") {
      c.lines = std::atoi(value.c_str());
    } else if (key == "exists") {
      c.exists.push_back(value);
    } else if (key == "absent") {
      c.absent.push_back(value);
    } else if (key == "run") {
      c.run = value;
    } else if (key == "exit") {
      c.exit_code = std::atoi(value.c_str());
    } else if (key == "expect") {
      c.expects.push_back(value);
    } else if (key == "timeout") {
      c.timeout = std::atoi(value.c_str());
    } else if (key == "known") {
      c.known = value;
    } else {
      fail("unknown key '" + key + "'");
    }
  }
  for (CatalogueCase& c : cases) {
    if (c.parse_error.empty() && (c.run.empty() && c.name != "catalogue_header")) {
      c.parse_error = "case " + c.name + " has no 'run:'";
    }
  }
  return cases;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Substitute(std::string text, const std::map<std::string, std::string>& names) {
  for (const auto& [name, path] : names) {
    const std::string token = "{" + name + "}";
    for (std::size_t at = text.find(token); at != std::string::npos;
         at = text.find(token, at + path.size())) {
      text.replace(at, token.size(), path);
    }
  }
  return text;
}

class BadInputCatalogueTest : public ::testing::TestWithParam<CatalogueCase> {};

TEST_P(BadInputCatalogueTest, ExitsWithAMessage) {
  const CatalogueCase& c = GetParam();
  ASSERT_TRUE(c.parse_error.empty()) << c.parse_error;
  const fs::path dir = fs::temp_directory_path() / ("workcell_catalogue_" + c.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::map<std::string, std::string> names{{"dir", dir.string()}, {"src", WORKCELL_SOURCE_DIR}};
  for (const CatalogueFile& f : c.files) {
    const fs::path path = dir / f.name;
    if (f.directory) {
      fs::create_directories(path);
    } else {
      fs::create_directories(path.parent_path());
      std::ofstream(path, std::ios::binary)
          << Substitute(f.content, {{"dir", dir.string()}, {"src", WORKCELL_SOURCE_DIR}});
    }
    names[f.name] = path.string();
  }
  for (const auto& [name, target] : c.links) {
    fs::create_symlink(target, dir / name);
    names[name] = (dir / name).string();
  }
  // `workcell ARGS` from the source folder, its output into the case's .stdout and .stderr.
  const auto run = [&](const std::string& args) {
    const std::string command = std::string("cd '") + WORKCELL_SOURCE_DIR + "' && timeout " +
                                std::to_string(c.timeout) + " '" + WORKCELL_BINARY + "' " + args +
                                " >'" + (dir / ".stdout").string() + "' 2>'" +
                                (dir / ".stderr").string() + "' </dev/null";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  for (const std::string& setup : c.setups) {
    const std::string args = Substitute(setup, names);
    ASSERT_EQ(run(args), 0) << "case " << c.name << ": setup workcell " << args
                            << "\nstderr: " << Slurp(dir / ".stderr");
  }
  for (const auto& [from, to] : c.copies) {
    fs::copy_file(dir / from, dir / to, fs::copy_options::overwrite_existing);
  }
  for (const CatalogueReplace& r : c.replaces) {
    std::string text = Slurp(dir / r.file);
    ASSERT_NE(text.find(r.from), std::string::npos)
        << "case " << c.name << ": '" << r.from << "' is not in " << r.file;
    for (std::size_t at = text.find(r.from); at != std::string::npos;
         at = text.find(r.from, at + r.to.size())) {
      text.replace(at, r.from.size(), r.to);
    }
    std::ofstream(dir / r.file, std::ios::binary) << text;
  }
  const std::string args = Substitute(c.run, names);
  const int exit_code = run(args);
  const std::string err = Slurp(dir / ".stderr");
  const std::string where = "case " + c.name + " (catalogue.txt line " + std::to_string(c.line) +
                            "): workcell " + args + "\nstderr: " + err;
  if (!c.known.empty()) {
    ADD_FAILURE() << "KNOWN BUG (" << c.name << "): " << c.known << "\n"
                  << where << "exit code today: " << exit_code;
  }
  EXPECT_EQ(exit_code, c.exit_code)
      << where << (exit_code == 124 ? "(timed out after " + std::to_string(c.timeout) + " s)" : "")
      << (exit_code > 128 ? "(killed by a signal)" : "");
  for (const std::string& expect : c.expects) {
    const std::string text = Substitute(expect, names);
    EXPECT_NE(err.find(text), std::string::npos) << "expected in stderr: " << text << "\n" << where;
  }
  const std::string out = Slurp(dir / ".stdout");
  for (const std::string& output : c.outputs) {
    const std::string text = Substitute(output, names);
    EXPECT_NE(out.find(text), std::string::npos) << "expected in stdout: " << text << "\n"
                                                 << where << "stdout: " << out;
  }
  if (c.lines >= 0) {
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), c.lines) << where;
  }
  for (const auto& [name, text] : c.contains) {
    EXPECT_NE(Slurp(dir / name).find(Substitute(text, names)), std::string::npos)
        << "expected in " << name << ": " << text << "\n"
        << where;
  }
  for (const std::string& name : c.exists) {
    EXPECT_TRUE(fs::exists(fs::symlink_status(dir / name))) << "expected " << name << "\n" << where;
  }
  for (const std::string& name : c.absent) {
    EXPECT_FALSE(fs::exists(fs::symlink_status(dir / name))) << "not expected: " << name << "\n"
                                                             << where;
  }
  if (c.exit_code == 2) {
    // One line "workcell CMD: error: ..." as for every bad input.
    EXPECT_EQ(err.find("error: "), err.rfind("error: ")) << "more than one error\n" << where;
  }
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputCatalogueTest, ::testing::ValuesIn(LoadCatalogue()),
                         [](const ::testing::TestParamInfo<CatalogueCase>& info) {
                           return info.param.bad_name ? "malformed_" + std::to_string(info.index)
                                                      : info.param.name;
                         });

}  // namespace
}  // namespace workcell
