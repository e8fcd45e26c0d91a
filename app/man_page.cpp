// Renders a man::Page as roff (man(7)).
#include "man_page.h"

#include <sstream>

namespace kjosim::man {

namespace {

// Text for roff: a backslash is \e, a '-' is \- (so options copy and paste as ASCII), and a line
// starting with '.' or '\'' is guarded with \& so it is not read as a request.
std::string escape(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-') {
      out += "\\-";
    } else {
      out += c;
    }
    line_start = c == '\n';
  }
  return out;
}

std::string upper(std::string s) {
  for (char& c : s) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return s;
}

void renderSection(std::ostringstream& out, const Section& s, bool sub) {
  out << (sub ? ".SS " : ".SH ") << "\"" << escape(sub ? s.title : upper(s.title)) << "\"\n";
  bool first = true;
  for (const std::string& p : s.paragraphs) {
    if (!first) out << ".PP\n";
    out << escape(p) << "\n";
    first = false;
  }
  for (const Option& o : s.options) {
    out << ".TP\n";
    std::string tag;
    for (const std::string& n : o.names) {
      if (!tag.empty()) tag += ", ";
      // Option names bold, a positional's name italic (man-pages(7) conventions).
      tag += (n.rfind('-', 0) == 0 ? "\\fB" : "\\fI") + escape(n) + "\\fR";
    }
    if (!o.value.empty()) tag += " \\fI" + escape(o.value) + "\\fR";
    out << tag << "\n" << escape(o.help.empty() ? "(no description)" : o.help) << "\n";
  }
  for (const Section& sub_section : s.subsections) renderSection(out, sub_section, true);
}

}  // namespace

std::string render(const Page& page) {
  std::ostringstream out;
  // No date in .TH: the page is generated at build time and must be the same bytes each build.
  out << ".TH \"" << escape(upper(page.name)) << "\" 1 \"\" \"KJO Sim " << escape(page.version)
      << "\" \"User Commands\"\n";
  out << ".SH NAME\n" << escape(page.name) << " \\- " << escape(page.summary) << "\n";
  out << ".SH SYNOPSIS\n";
  bool first = true;
  for (const std::string& line : page.synopsis) {
    if (!first) out << ".br\n";
    out << escape(line) << "\n";
    first = false;
  }
  for (const Section& s : page.sections) renderSection(out, s, false);
  return out.str();
}

std::vector<Section> commonSections(const std::string& other_program) {
  Section data{"Data", {}, {}, {}};
  data.paragraphs = {
      "The bundled patient profiles, example trajectories (profiles/trajectories/) and example "
      "studies (profiles/studies/) are read from the first of these that applies:",
      "1. $KJOSIM_PROFILES_DIR, the profiles folder itself;",
      "2. $KJOSIM_DATA_DIR, a folder holding profiles/;",
      "3. the build tree: a file kjosim-build-tree.txt in the program's folder or up to three "
      "folders above it, naming the source folder;",
      "4. the install prefix: the program's folder/../share/kjosim, e.g. /usr/share/kjosim for "
      "/usr/bin/kjosim.",
      "kjosim-cli profiles prints the folder found and the rule that found it. User profiles "
      "(yours, editable) live in $KJOSIM_USER_DIR, else $XDG_DATA_HOME/KJOSim/kjosim/profiles "
      "($XDG_DATA_HOME defaults to ~/.local/share); a user profile hides a bundled one of the "
      "same name."};
  Section env{"Environment", {}, {}, {}};
  env.options = {
      {{"KJOSIM_DATA_DIR"}, "", "Data folder holding profiles/ (overrides the built-in lookup)."},
      {{"KJOSIM_PROFILES_DIR"}, "", "The bundled profiles folder itself (overrides everything)."},
      {{"KJOSIM_USER_DIR"}, "", "Your profiles folder (and kjosim's settings file, kjosim.conf)."},
      {{"XDG_DATA_HOME"}, "", "Base of the default user profiles folder."}};
  Section files{"Files", {}, {}, {}};
  files.options = {
      {{"/usr/share/kjosim/profiles/*.json"}, "", "Bundled patient profiles (read-only)."},
      {{"/usr/share/kjosim/profiles/trajectories/"}, "", "Example exercises."},
      {{"/usr/share/kjosim/profiles/studies/"}, "", "Example population studies."},
      {{"~/.local/share/KJOSim/kjosim/profiles/"}, "", "Your own profiles."}};
  Section see{"See also", {other_program + "(1)"}, {}, {}};
  return {data, env, files, see};
}

}  // namespace kjosim::man
