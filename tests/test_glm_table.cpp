// Keeps docs/glm.md and the public headers in step.
//
// Every function declared [[nodiscard]] in a public header include/xform/<h>.hpp (except
// config.hpp, io.hpp, glm.hpp and xform.hpp, which declare no math) must be named in the first
// column of a row of the section `## <h>.hpp` of docs/glm.md, and every row's name must be
// declared in its section's header. Operators are not required, but a row may name one
// (`operator*(quat, quat)`) and is then checked the same way. Functions inside
// `namespace detail` are internal and ignored.
//
// The header scanner works on the text: comments, string and character literals and
// preprocessor lines are blanked first; after each [[nodiscard]] (or a macro whose definition
// contains it) the declared name is the identifier right before the first '(' that is not part
// of a template argument list or a macro call (an ALL_CAPS identifier followed by '(').
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

// ==== reading headers ============================================================================

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

/// Blanks comments and the contents of string and character literals (keeping the quotes and
/// every newline), so that nothing inside them is mistaken for code.
std::string strip_comments_and_literals(const std::string& s) {
    std::string out = s;
    const std::size_t n = s.size();
    std::size_t i = 0;
    auto blank = [&](std::size_t from, std::size_t to) {
        for (std::size_t k = from; k < to && k < n; ++k)
            if (out[k] != '\n') out[k] = ' ';
    };
    while (i < n) {
        const char c = s[i];
        if (c == '/' && i + 1 < n && s[i + 1] == '/') {
            const std::size_t e = s.find('\n', i);
            blank(i, e == std::string::npos ? n : e);
            i = e == std::string::npos ? n : e;
        } else if (c == '/' && i + 1 < n && s[i + 1] == '*') {
            const std::size_t e = s.find("*/", i + 2);
            const std::size_t end = e == std::string::npos ? n : e + 2;
            blank(i, end);
            i = end;
        } else if (c == 'R' && i + 1 < n && s[i + 1] == '"' && (i == 0 || !is_ident_char(s[i - 1]))) {
            // raw string R"delim( ... )delim"
            const std::size_t open = s.find('(', i + 2);
            if (open == std::string::npos) break;
            const std::string close = ")" + s.substr(i + 2, open - i - 2) + "\"";
            const std::size_t e = s.find(close, open);
            const std::size_t end = e == std::string::npos ? n : e + close.size();
            blank(i + 1, end);
            i = end;
        } else if (c == '"' || (c == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(s[i - 1])) && i + 1 < n &&
                                               std::isxdigit(static_cast<unsigned char>(s[i + 1]))))) {
            // a literal (a quote between two hex digits is a digit separator, 1'000)
            std::size_t k = i + 1;
            while (k < n && s[k] != c && s[k] != '\n') k += (s[k] == '\\') ? std::size_t{2} : std::size_t{1};
            blank(i + 1, k);
            i = k + 1;
        } else {
            ++i;
        }
    }
    return out;
}

const std::regex& nodiscard_attribute() {
    static const std::regex r(R"(\[\[[^\]]*\bnodiscard\b[^\]]*\]\])");
    return r;
}

/// Blanks preprocessor directives (with their continuation lines) and returns the names of
/// macros whose definition contains [[nodiscard]]: those mark declarations too.
std::string strip_preprocessor(const std::string& s, std::set<std::string>& nodiscard_macros) {
    std::string out;
    std::istringstream in(s);
    std::string line;
    bool continued = false;
    std::string directive;
    while (std::getline(in, line)) {
        const std::size_t first = line.find_first_not_of(" \t");
        const bool starts = !continued && first != std::string::npos && line[first] == '#';
        if (starts || continued) {
            directive += line + " ";
            continued = !line.empty() && line.back() == '\\';
            if (!continued) {
                static const std::regex def(R"(^\s*#\s*define\s+([A-Za-z_]\w*)(.*)$)");
                std::smatch m;
                if (std::regex_match(directive, m, def) && std::regex_search(m[2].str(), nodiscard_attribute()))
                    nodiscard_macros.insert(m[1].str());
                directive.clear();
            }
            out += std::string(line.size(), ' ') + "\n";
        } else {
            out += line + "\n";
        }
    }
    return out;
}

/// [begin, end) ranges of `namespace detail { ... }` blocks.
std::vector<std::pair<std::size_t, std::size_t>> detail_ranges(const std::string& s) {
    std::vector<std::pair<std::size_t, std::size_t>> r;
    static const std::regex ns(R"(\bnamespace\s+(?:[A-Za-z_]\w*\s*::\s*)*detail\s*\{)");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), ns); it != std::sregex_iterator(); ++it) {
        const std::size_t open = static_cast<std::size_t>(it->position() + it->length() - 1);
        int depth = 0;
        std::size_t k = open;
        for (; k < s.size(); ++k) {
            if (s[k] == '{') ++depth;
            if (s[k] == '}' && --depth == 0) break;
        }
        r.emplace_back(open, k);
    }
    return r;
}

/// Index just past the bracket that closes the one at s[i] ('(' or '<'); parentheses nest in
/// angle brackets.
std::size_t skip_balanced(const std::string& s, std::size_t i) {
    const char open = s[i];
    const char close = open == '(' ? ')' : (open == '<' ? '>' : ']');
    int depth = 0;
    for (; i < s.size(); ++i) {
        if (s[i] == '(' && open != '(') {
            i = skip_balanced(s, i) - 1;
            continue;
        }
        if (s[i] == open) ++depth;
        if (s[i] == close && --depth == 0) return i + 1;
    }
    return s.size();
}

bool is_macro_like(const std::string& w) {
    static const std::set<std::string> keywords = {"decltype", "alignas", "alignof", "noexcept", "sizeof", "requires",
                                                   "__attribute__", "__declspec", "static_assert", "explicit"};
    if (keywords.count(w)) return true;
    return w.size() > 1 && std::all_of(w.begin(), w.end(), [](char c) { return std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'; });
}

/// The normalized operator name at s[i] (just after the keyword `operator`): "operator+",
/// "operator[]", "operator()", "operator\"\"_deg", "operator bool".
std::string read_operator(const std::string& s, std::size_t& i) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    std::string sym;
    if (s.compare(i, 2, "()") == 0) {
        i += 2;
        return "operator()";
    }
    if (s.compare(i, 2, "\"\"") == 0) {
        i += 2;
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        while (i < s.size() && is_ident_char(s[i])) sym += s[i++];
        return "operator\"\"" + sym;
    }
    static const std::string symbols = "+-*/%^&|~!=<>,[]";
    while (i < s.size() && (symbols.find(s[i]) != std::string::npos || std::isspace(static_cast<unsigned char>(s[i])))) {
        if (!std::isspace(static_cast<unsigned char>(s[i]))) sym += s[i];
        ++i;
    }
    if (!sym.empty()) return "operator" + sym;
    while (i < s.size() && (is_ident_char(s[i]) || s[i] == ':' || s[i] == ' ')) sym += s[i++];  // conversion
    while (!sym.empty() && sym.back() == ' ') sym.pop_back();
    return "operator " + sym;
}

/// The name declared after a [[nodiscard]] that ends at `from`, if the declaration is a function.
std::optional<std::string> declared_name(const std::string& s, std::size_t from) {
    std::size_t i = from;
    std::string last;
    const std::size_t limit = std::min(s.size(), from + 4000);
    while (i < limit) {
        const char c = s[i];
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (is_ident_start(c)) {
            std::string w;
            while (i < s.size() && is_ident_char(s[i])) w += s[i++];
            if (w == "operator") return read_operator(s, i);
            last = w;
        } else if (c == '<') {
            if (last.empty()) return std::nullopt;
            i = skip_balanced(s, i);  // template arguments of a return type
        } else if (c == '(') {
            if (!last.empty() && !is_macro_like(last)) return last;
            i = skip_balanced(s, i);  // a macro call or decltype(...)
            last.clear();
        } else if (c == '[' && i + 1 < s.size() && s[i + 1] == '[') {
            const std::size_t e = s.find("]]", i);
            i = e == std::string::npos ? s.size() : e + 2;
        } else if (c == ':' ) {
            ++i;  // a qualified name: the last identifier wins
        } else if (c == '{' || c == ';' || c == '=' || c == '}' || c == '[') {
            return std::nullopt;  // not a function declaration (a [[nodiscard]] type, a variable)
        } else {
            last.clear();  // '*', '&', ',' ...: what follows is the name or more of the type
            ++i;
        }
    }
    return std::nullopt;
}

struct header_names {
    std::set<std::string> functions;  ///< non-operator names: each needs a row
    std::set<std::string> operators;  ///< operator names: rows allowed, not required
};

/// Scans one header's text. `extra_markers`: macros (from any header) that expand to [[nodiscard]].
header_names scan_header(const std::string& text, std::set<std::string> extra_markers = {}) {
    const std::string code = strip_preprocessor(strip_comments_and_literals(text), extra_markers);
    const auto hidden = detail_ranges(code);
    auto in_detail = [&](std::size_t p) {
        return std::any_of(hidden.begin(), hidden.end(), [&](const auto& r) { return p > r.first && p < r.second; });
    };
    std::vector<std::size_t> marks;
    for (auto it = std::sregex_iterator(code.begin(), code.end(), nodiscard_attribute()); it != std::sregex_iterator(); ++it)
        marks.push_back(static_cast<std::size_t>(it->position() + it->length()));
    for (const std::string& m : extra_markers) {
        const std::regex word("\\b" + m + "\\b");
        for (auto it = std::sregex_iterator(code.begin(), code.end(), word); it != std::sregex_iterator(); ++it)
            marks.push_back(static_cast<std::size_t>(it->position() + it->length()));
    }
    header_names out;
    for (const std::size_t p : marks) {
        if (in_detail(p)) continue;
        if (const auto name = declared_name(code, p)) (name->rfind("operator", 0) == 0 ? out.operators : out.functions).insert(*name);
    }
    return out;
}

// ==== reading docs/glm.md =========================================================================

struct table_row {
    std::string section;  ///< e.g. "vec.hpp"
    std::string name;     ///< e.g. "normalize", "operator*"
    int line = 0;
    std::string text;
};

/// The function named by the text inside the first backticks of a row's first cell:
/// `normalize(vec)` -> normalize, `quat::from_wxyz` -> from_wxyz, `mat3<T>::row(r)` -> row,
/// `operator*(quat, quat)` -> operator*.
std::string name_of_cell(std::string code) {
    const std::size_t op = code.find("operator");
    if (op != std::string::npos && (op == 0 || !is_ident_char(code[op - 1]))) {
        std::size_t i = op + 8;
        std::string name = read_operator(code, i);
        return name;
    }
    const std::size_t paren = code.find('(');
    if (paren != std::string::npos) code = code.substr(0, paren);
    // drop template argument lists
    std::string flat;
    int depth = 0;
    for (const char c : code) {
        if (c == '<') ++depth;
        else if (c == '>') --depth;
        else if (depth == 0) flat += c;
    }
    static const std::regex ident(R"([A-Za-z_]\w*)");
    std::string last;
    for (auto it = std::sregex_iterator(flat.begin(), flat.end(), ident); it != std::sregex_iterator(); ++it) last = it->str();
    return last;
}

/// The backticked names on the `Pending sections:` line(s): headers without a section yet.
std::set<std::string> read_pending(const std::string& md) {
    std::set<std::string> out;
    std::istringstream in(md);
    std::string line;
    static const std::regex tick("`([^`]+)`");
    while (std::getline(in, line)) {
        if (line.rfind("Pending sections:", 0) != 0) continue;
        for (auto it = std::sregex_iterator(line.begin(), line.end(), tick); it != std::sregex_iterator(); ++it) out.insert((*it)[1].str());
    }
    return out;
}

/// Rows of the `## <name>.hpp` sections (other `##` headings end a section); problems (rows
/// without a name in backticks) go to `errors`. `sections` receives every header section seen.
std::vector<table_row> read_table(const std::string& md, std::vector<std::string>& errors, std::set<std::string>* sections = nullptr) {
    std::vector<table_row> rows;
    std::istringstream in(md);
    std::string line, section;
    int n = 0;
    static const std::regex heading(R"(^##\s+(\S+)\s*$)");
    static const std::regex separator(R"(^\s*:?-+:?\s*$)");
    while (std::getline(in, line)) {
        ++n;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::smatch m;
        if (line.rfind("## ", 0) == 0) {
            section = std::regex_match(line, m, heading) && m[1].str().size() > 4 && m[1].str().compare(m[1].str().size() - 4, 4, ".hpp") == 0
                          ? m[1].str()
                          : std::string();
            if (sections && !section.empty()) sections->insert(section);
            continue;
        }
        if (line.rfind("# ", 0) == 0) section.clear();
        if (section.empty() || line.empty() || line[0] != '|') continue;
        const std::size_t bar = line.find('|', 1);
        const std::string cell = line.substr(1, bar == std::string::npos ? std::string::npos : bar - 1);
        if (std::regex_match(cell, separator)) continue;
        const std::size_t a = cell.find('`');
        const std::size_t b = a == std::string::npos ? a : cell.find('`', a + 1);
        if (a == std::string::npos || b == std::string::npos) {
            if (cell.find("xform") == std::string::npos)  // the column header row
                errors.push_back("docs/glm.md:" + std::to_string(n) + ": no function name in backticks: " + line);
            continue;
        }
        rows.push_back({section, name_of_cell(cell.substr(a + 1, b - a - 1)), n, line});
    }
    return rows;
}

// ==== the real inputs ================================================================================

const fs::path& source_dir() {
    static const fs::path p = XFORM_SOURCE_DIR;
    return p;
}

/// Every public header's names, keyed by file name; the macros that expand to [[nodiscard]]
/// are collected from all headers (config.hpp included) first.
std::map<std::string, header_names> scan_public_headers(bool only_documented) {
    static const std::set<std::string> excluded = {"config.hpp", "io.hpp", "glm.hpp", "xform.hpp"};
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(source_dir() / "include" / "xform"))
        if (e.is_regular_file() && e.path().extension() == ".hpp") files.push_back(e.path());
    std::set<std::string> macros;
    for (const auto& f : files) (void)strip_preprocessor(strip_comments_and_literals(read_text(f)), macros);
    std::map<std::string, header_names> out;
    for (const auto& f : files) {
        const std::string name = f.filename().string();
        if (only_documented && excluded.count(name)) continue;
        out[name] = scan_header(read_text(f), macros);
    }
    return out;
}

struct glm_doc {
    std::vector<table_row> rows;
    std::set<std::string> sections;  ///< headers that have a `## <header>` section
    std::set<std::string> pending;   ///< headers on the `Pending sections:` line
    std::vector<std::string> errors;
};

glm_doc read_glm_md() {
    glm_doc d;
    const fs::path p = source_dir() / "docs" / "glm.md";
    if (!fs::exists(p)) {
        d.errors.push_back("missing " + p.string());
        return d;
    }
    const std::string md = read_text(p);
    d.rows = read_table(md, d.errors, &d.sections);
    d.pending = read_pending(md);
    return d;
}

} // namespace

// ==== the scanner, on text written to exercise it ================================================

TEST(GlmTableParser, FindsNamesThroughQualifiersTemplatesAndLineBreaks) {
    const std::string text = R"hdr(
#define MY_PURE [[nodiscard]] constexpr
#define NOT_A_MARKER(x) x
// [[nodiscard]] commented_out(int);
/* [[nodiscard]] also_commented(int); */
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> plain(const vec3<T>& a) noexcept;
template <class T, int N = 3>
[[nodiscard]] XFORM_HD static inline
    typename std::enable_if_t<(N > 2), vec<N, T>>
    multi_line
    (const vec<N, T>& v) noexcept;
[[nodiscard]] XFORM_DEPRECATED("use other(x)") float after_macro_call(float x);
[[nodiscard("reason (with parens)")]] int with_reason(int);
[[nodiscard, gnu::pure]] int attribute_list(int);
[[nodiscard]] auto trailing(int x) -> decltype(x + 1);
[[nodiscard]] inline const char* text_arg(const char* s = "f(") noexcept;
[[nodiscard]] XFORM_HD constexpr T& operator[](int i) noexcept;
[[nodiscard]] constexpr deg<double> operator""_deg(long double v) noexcept;
[[nodiscard]] bool operator==(const A&, const A&);
[[nodiscard]] A operator()(int) const;
struct [[nodiscard]] result_type { int value; };
MY_PURE int through_macro(int);
struct S {
    [[nodiscard]] XFORM_HD static constexpr S member_fn() noexcept { return {}; }
    [[nodiscard]] XFORM_HD std::array<int, (2 > 1 ? 3 : 4)> array_return() const;
};
namespace detail {
[[nodiscard]] int hidden(int);
namespace inner { struct X {}; }
[[nodiscard]] int hidden_too(int);
}
[[nodiscard]] constexpr long digit_separators(long x = 1'000'000) noexcept;
)hdr";
    const auto names = scan_header(text);
    const std::set<std::string> expected = {"plain",   "multi_line", "after_macro_call", "with_reason", "attribute_list",   "trailing",
                                            "text_arg", "through_macro", "member_fn",      "array_return", "digit_separators"};
    EXPECT_EQ(names.functions, expected);
    const std::set<std::string> ops = {"operator[]", "operator\"\"_deg", "operator==", "operator()"};
    EXPECT_EQ(names.operators, ops);
}

TEST(GlmTableParser, ReadsRowNamesInTheirSections) {
    const std::string md = R"md(# title
| xform | GLM counterpart (header) | relation tested |
| `ignored_before_any_section` | - | - |
## vec.hpp
| xform | GLM counterpart (header) | relation tested |
|---|---|---|
| `normalize(vec)` | `glm::normalize` | within 3 eps |
| `vec3::unit_x` | no GLM counterpart | exact |
| `mat3<T>::from_rows(r0, r1, r2)` | `glm::rowMajor3` | exact |
| `operator*(vec, T)` | `operator*` | exact |
| `dot` | `glm::dot` | within N eps |
## Notes
| `not_in_a_header_section` | | |
## quat.hpp
|:--|:-:|--:|
| `quat::from_wxyz` | `glm::quat(w, x, y, z)` | exact |
| no name here | | |
)md";
    std::vector<std::string> errors;
    const auto rows = read_table(md, errors);
    std::vector<std::pair<std::string, std::string>> got;
    for (const auto& r : rows) got.emplace_back(r.section, r.name);
    const std::vector<std::pair<std::string, std::string>> want = {{"vec.hpp", "normalize"}, {"vec.hpp", "unit_x"}, {"vec.hpp", "from_rows"},
                                                                   {"vec.hpp", "operator*"}, {"vec.hpp", "dot"},    {"quat.hpp", "from_wxyz"}};
    EXPECT_EQ(got, want);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("no name here"), std::string::npos);
}

// ==== the table against the headers ==================================================================

TEST(GlmTable, ScansTheCoreHeaders) {
    // Guards against a scanner that finds nothing (and so passes everything).
    const auto headers = scan_public_headers(true);
    for (const char* h : {"angle.hpp", "vec.hpp", "mat.hpp", "quat.hpp"}) ASSERT_TRUE(headers.count(h)) << h;
    EXPECT_TRUE(headers.at("vec.hpp").functions.count("normalize"));
    EXPECT_TRUE(headers.at("mat.hpp").functions.count("determinant"));
    EXPECT_TRUE(headers.at("quat.hpp").functions.count("from_wxyz"));
    EXPECT_TRUE(headers.at("angle.hpp").functions.count("radians"));
    EXPECT_TRUE(headers.at("quat.hpp").operators.count("operator*"));
    EXPECT_FALSE(headers.at("vec.hpp").functions.count("min_nan")) << "namespace detail is internal";
    if (std::getenv("XFORM_GLM_TABLE_DUMP")) {  // XFORM_GLM_TABLE_DUMP=1 ./test_glm_table: what needs rows
        for (const auto& [header, names] : scan_public_headers(false)) {
            std::printf("%s:", header.c_str());
            for (const auto& n : names.functions) std::printf(" %s", n.c_str());
            std::printf("\n  operators:");
            for (const auto& n : names.operators) std::printf(" %s", n.c_str());
            std::printf("\n");
        }
    }
}

TEST(GlmTable, EveryPublicFunctionHasARowInItsHeadersSection) {
    const glm_doc doc = read_glm_md();
    std::map<std::string, std::set<std::string>> documented;
    for (const auto& r : doc.rows) documented[r.section].insert(r.name);
    std::string missing, no_section;
    int count = 0;
    for (const auto& [header, names] : scan_public_headers(true)) {
        if (names.functions.empty()) continue;
        if (!doc.sections.count(header)) {
            if (doc.pending.count(header))
                std::printf("[glm table] pending section: %s (%zu functions without rows)\n", header.c_str(), names.functions.size());
            else
                no_section += "\n  " + header + " (" + std::to_string(names.functions.size()) + " functions)";
            continue;
        }
        for (const auto& name : names.functions)
            if (!documented[header].count(name)) {
                missing += "\n  " + header + ": " + name;
                ++count;
            }
    }
    EXPECT_TRUE(missing.empty()) << count << " public function(s) without a row in docs/glm.md (add a row to the `## <header>` "
                                 << "section: xform name in backticks, GLM counterpart (header), relation tested):" << missing;
    EXPECT_TRUE(no_section.empty()) << "public header(s) with neither a `## <header>` section in docs/glm.md nor an entry on its "
                                    << "`Pending sections:` line:" << no_section;
    for (const auto& e : doc.errors) ADD_FAILURE() << e;
}

TEST(GlmTable, EveryRowNamesAFunctionDeclaredInItsHeader) {
    const glm_doc doc = read_glm_md();
    const auto headers = scan_public_headers(false);
    std::string stale;
    for (const auto& r : doc.rows) {
        const auto it = headers.find(r.section);
        if (it == headers.end()) {
            stale += "\n  docs/glm.md:" + std::to_string(r.line) + ": section `## " + r.section + "` names no header in include/xform/";
            continue;
        }
        if (!it->second.functions.count(r.name) && !it->second.operators.count(r.name))
            stale += "\n  docs/glm.md:" + std::to_string(r.line) + ": `" + r.name + "` is not a [[nodiscard]] function of " + r.section;
    }
    EXPECT_TRUE(stale.empty()) << "stale rows in docs/glm.md:" << stale;
    EXPECT_FALSE(doc.rows.empty()) << "docs/glm.md has no rows";
}

TEST(GlmTable, PendingSectionsAreHeadersWithoutASection) {
    const glm_doc doc = read_glm_md();
    const auto headers = scan_public_headers(false);
    for (const auto& p : doc.pending) {
        EXPECT_FALSE(doc.sections.count(p)) << p << " has a section in docs/glm.md: remove it from the `Pending sections:` line";
        if (!headers.count(p)) std::printf("[glm table] pending entry %s names no header in include/xform/\n", p.c_str());
    }
}
