#include "lib/report/builder.hpp"

#include <algorithm>
#include <sstream>

namespace grainproof::report {

void ReportBuilder::heading(int level, const std::string& text) { blocks_.push_back({Kind::heading, level, {text}, {}}); }
void ReportBuilder::paragraph(const std::string& text) { blocks_.push_back({Kind::paragraph, 0, {text}, {}}); }
void ReportBuilder::math_block(const std::string& latex) { blocks_.push_back({Kind::math, 0, {latex}, {}}); }
void ReportBuilder::bullets(const std::vector<std::string>& items) { blocks_.push_back({Kind::bullets, 0, items, {}}); }
void ReportBuilder::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  blocks_.push_back({Kind::table, 0, header, rows});
}
void ReportBuilder::figure(const std::string& path, const std::string& caption) {
  blocks_.push_back({Kind::figure, 0, {path, caption}, {}});
}
void ReportBuilder::code(const std::vector<std::string>& lines) { blocks_.push_back({Kind::code, 0, lines, {}}); }

namespace {
std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

// Applies latex_escape outside $...$ and keeps math as is.
std::string latex_text(const std::string& s) {
  std::string out, chunk;
  bool math = false;
  for (char c : s) {
    if (c == '$') {
      out += math ? chunk : latex_escape(chunk);
      out += '$';
      chunk.clear();
      math = !math;
    } else {
      chunk += c;
    }
  }
  out += math ? chunk : latex_escape(chunk);
  return out;
}
}  // namespace

std::string latex_escape(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '-' && i + 1 < text.size() && text[i + 1] == '>') {  // "->" would print as an inverted question mark
      out += "$\\to$";
      ++i;
      continue;
    }
    if (c == '<' || c == '>') {  // not in the OT1 text font
      out += c == '<' ? "$<$" : "$>$";
      continue;
    }
    switch (c) {
      case '_':
        out += "\\_";
        break;
      case '%':
        out += "\\%";
        break;
      case '&':
        out += "\\&";
        break;
      case '#':
        out += "\\#";
        break;
      case '{':
        out += "\\{";
        break;
      case '}':
        out += "\\}";
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '`':
        break;  // Markdown code ticks have no meaning in LaTeX
      default:
        out += c;
    }
  }
  return out;
}

std::string ReportBuilder::markdown() const {
  std::ostringstream o;
  o << "# " << title_ << "\n\n";
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Kind::heading:
        o << std::string(static_cast<std::size_t>(b.level + 1), '#') << ' ' << b.cells[0] << "\n\n";
        break;
      case Kind::paragraph:
        o << b.cells[0] << "\n\n";
        break;
      case Kind::math:
        o << "$$\n" << b.cells[0] << "\n$$\n\n";
        break;
      case Kind::bullets:
        for (const auto& i : b.cells) o << "- " << i << "\n";
        o << "\n";
        break;
      case Kind::table:
        o << '|';
        for (const auto& h : b.cells) o << ' ' << md_cell(h) << " |";
        o << "\n|";
        for (std::size_t i = 0; i < b.cells.size(); ++i) o << "---|";
        o << "\n";
        for (const auto& r : b.rows) {
          o << '|';
          for (const auto& c : r) o << ' ' << md_cell(c) << " |";
          o << "\n";
        }
        o << "\n";
        break;
      case Kind::figure:
        o << "![" << b.cells[1] << "](" << b.cells[0] << ")\n\n";
        break;
      case Kind::code:
        for (const auto& l : b.cells) o << "    " << l << "\n";
        o << "\n";
        break;
    }
  }
  return o.str();
}

std::string ReportBuilder::latex() const {
  std::ostringstream o;
  o << "\\documentclass[10pt]{article}\n\\usepackage[margin=2cm,landscape]{geometry}\n"
       "\\usepackage{amsmath,amssymb,longtable,booktabs,graphicx}\n\\allowdisplaybreaks\n"
       "\\title{"
    << latex_text(title_) << "}\n\\date{}\n\\begin{document}\n\\maketitle\n";
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Kind::heading: {
        const char* cmd = b.level <= 1 ? "section" : b.level == 2 ? "subsection" : "subsubsection";
        o << "\\" << cmd << "*{" << latex_text(b.cells[0]) << "}\n";
        break;
      }
      case Kind::paragraph:
        o << latex_text(b.cells[0]) << "\n\n";
        break;
      case Kind::math:
        o << "\\begin{equation*}\n" << b.cells[0] << "\n\\end{equation*}\n";
        break;
      case Kind::bullets:
        o << "\\begin{itemize}\n";
        for (const auto& i : b.cells) o << "\\item " << latex_text(i) << "\n";
        o << "\\end{itemize}\n";
        break;
      case Kind::table: {
        // a table wider than the landscape page at \small (about 150 characters of its widest cells) is set smaller,
        // one wider than about 185 characters at \scriptsize smaller still
        std::vector<std::size_t> width(b.cells.size(), 0);
        for (std::size_t i = 0; i < b.cells.size(); ++i) width[i] = b.cells[i].size();
        for (const auto& r : b.rows)
          for (std::size_t i = 0; i < r.size() && i < width.size(); ++i) width[i] = std::max(width[i], r[i].size());
        std::size_t total = 0;
        for (std::size_t w : width) total += w + 2;
        o << (total > 185   ? "{\\tiny\\setlength{\\tabcolsep}{2pt}"
              : total > 150 ? "{\\scriptsize\\setlength{\\tabcolsep}{3pt}"
                            : "{\\small")
          << "\\begin{longtable}{" << std::string(b.cells.size(), 'l') << "}\n\\toprule\n";
        for (std::size_t i = 0; i < b.cells.size(); ++i) o << (i ? " & " : "") << latex_text(b.cells[i]);
        o << " \\\\\n\\midrule\n\\endhead\n";
        for (const auto& r : b.rows) {
          for (std::size_t i = 0; i < r.size(); ++i) o << (i ? " & " : "") << latex_text(r[i]);
          o << " \\\\\n";
        }
        o << "\\bottomrule\n\\end{longtable}}\n";
        break;
      }
      case Kind::figure:
        o << "\\begin{figure}[h]\\centering\\includegraphics[width=0.7\\textwidth]{" << b.cells[0] << "}\\caption*{"
          << latex_text(b.cells[1]) << "}\\end{figure}\n";
        break;
      case Kind::code:
        o << "\\begin{verbatim}\n";
        for (const auto& l : b.cells) o << l << "\n";
        o << "\\end{verbatim}\n";
        break;
    }
  }
  o << "\\end{document}\n";
  return o.str();
}

std::string radical_latex(const std::string& canonical) {
  // Terms separated by " + " / " - " (the canonical form of theory/exact/q23.hpp, optionally with pi).
  if (canonical.rfind("pi*(", 0) == 0 && canonical.back() == ')')
    return "\\pi\\left(" + radical_latex(canonical.substr(4, canonical.size() - 5)) + "\\right)";
  std::string out;
  std::size_t i = 0;
  bool first = true;
  while (i < canonical.size()) {
    std::string sign;
    if (canonical.compare(i, 3, " + ") == 0)
      sign = " + ", i += 3;
    else if (canonical.compare(i, 3, " - ") == 0)
      sign = " - ", i += 3;
    else if (first && canonical[i] == '-')
      sign = "-", i += 1;
    std::size_t j = i;
    while (j < canonical.size() && canonical.compare(j, 3, " + ") != 0 && canonical.compare(j, 3, " - ") != 0) ++j;
    std::string term = canonical.substr(i, j - i);
    i = j;
    first = false;
    std::string num = term, den;
    if (auto slash = term.rfind('/'); slash != std::string::npos) num = term.substr(0, slash), den = term.substr(slash + 1);
    std::string tex;
    std::size_t k = 0;
    while (k < num.size()) {  // factors separated by '*'
      std::size_t e = num.find('*', k);
      std::string f = num.substr(k, e == std::string::npos ? std::string::npos : e - k);
      if (f == "pi")
        tex += "\\pi";
      else if (f.rfind("sqrt(", 0) == 0)
        tex += "\\sqrt{" + f.substr(5, f.size() - 6) + "}";
      else
        tex += f;
      if (e == std::string::npos) break;
      k = e + 1;
    }
    out += sign + (den.empty() ? tex : "\\frac{" + tex + "}{" + den + "}");
  }
  return out;
}

}  // namespace grainproof::report
