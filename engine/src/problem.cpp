#include "kjosim/problem.h"

namespace kjosim {

std::string FieldProblem::message() const {
  return value.empty() ? rule : rule + " (" + value_label + " " + value + ")";
}

std::string FieldProblem::str() const {
  return path.empty() ? message() : path + ": " + message();
}

std::string FieldProblem::section() const {
  return path.substr(0, path.find('.'));
}

FieldProblems problemsUnder(const FieldProblems& problems, std::string_view section) {
  FieldProblems out;
  for (const FieldProblem& p : problems) {
    if (p.path == section) {
      out.push_back(p);
      out.back().path.clear();
    } else if (p.path.size() > section.size() && p.path.compare(0, section.size(), section) == 0 &&
               p.path[section.size()] == '.') {
      out.push_back(p);
      out.back().path.erase(0, section.size() + 1);
    }
  }
  return out;
}

void appendUnder(FieldProblems& out, const FieldProblems& problems, std::string_view section) {
  for (FieldProblem p : problems) {
    if (!section.empty())
      p.path = p.path.empty() ? std::string(section) : std::string(section) + "." + p.path;
    out.push_back(std::move(p));
  }
}

std::string joinProblems(const FieldProblems& problems, std::string_view separator) {
  std::string all;
  for (const FieldProblem& p : problems) {
    if (!all.empty()) all += separator;
    all += p.str();
  }
  return all;
}

std::string Problem::str() const {
  std::string s = file;
  if (!where.empty()) s += (s.empty() ? "" : ": ") + where;
  return s + (s.empty() ? "" : ": ") + what;
}

Problem inFile(const FieldProblem& problem, const std::string& file, std::string_view prefix) {
  std::string where = problem.path;
  if (!prefix.empty())
    where = where.empty() ? std::string(prefix) : std::string(prefix) + "." + where;
  return {file, std::move(where), problem.message()};
}

}  // namespace kjosim
