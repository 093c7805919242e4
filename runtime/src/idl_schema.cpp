#include "footfall/runtime/idl_schema.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cstring>
#include <set>
#include <sstream>

#include "footfall_msgs/types.hpp"

namespace footfall::runtime {

namespace {

// ---- Lexing: identifiers, numbers, and the punctuation the subset uses. -------------
struct Token {
  std::string text;
  int line = 0;
};

std::vector<Token> Lex(const std::string& s, const std::string& file) {
  std::vector<Token> out;
  int line = 1;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\n') { ++line; ++i; continue; }
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    if (c == '#') {  // preprocessor lines: guards and includes; the schema holds every file
      while (i < s.size() && s[i] != '\n') ++i;
      continue;
    }
    if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') ++i;
      continue;
    }
    if (s.compare(i, 2, "/*") == 0) {
      const auto end = s.find("*/", i + 2);
      if (end == std::string::npos) throw IdlError(fmt::format("{}:{}: unterminated comment", file, line));
      for (std::size_t k = i; k < end; ++k) line += s[k] == '\n';
      i = end + 2;
      continue;
    }
    if (s.compare(i, 2, "::") == 0) { out.push_back({"::", line}); i += 2; continue; }
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '@') {
      std::size_t j = i + 1;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      out.push_back({s.substr(i, j - i), line});
      i = j;
      continue;
    }
    if (std::strchr("{}<>;,[]()=", c)) { out.push_back({std::string(1, c), line}); ++i; continue; }
    throw IdlError(fmt::format("{}:{}: unexpected character '{}'", file, line, c));
  }
  return out;
}

const std::set<std::string> kPrimitives = {"boolean", "octet", "char", "int8", "uint8", "int16", "uint16",
                                           "int32", "uint32", "int64", "uint64", "float", "double",
                                           "short", "long"};

class Parser {
 public:
  Parser(std::vector<Token> t, std::string file, std::map<std::string, IdlStruct>* out)
      : t_(std::move(t)), file_(std::move(file)), out_(out) {}

  void Parse() {
    while (!AtEnd()) Definition();
  }

 private:
  bool AtEnd() const { return i_ >= t_.size(); }
  const std::string& Peek() const {
    static const std::string kEnd;
    return AtEnd() ? kEnd : t_[i_].text;
  }
  [[noreturn]] void Fail(const std::string& what) const {
    const int line = AtEnd() ? (t_.empty() ? 0 : t_.back().line) : t_[i_].line;
    throw IdlError(fmt::format("{}:{}: {}", file_, line, what));
  }
  std::string Next() {
    if (AtEnd()) Fail("unexpected end of file");
    return t_[i_++].text;
  }
  void Expect(const std::string& s) {
    if (Peek() != s) Fail(fmt::format("expected '{}', found '{}'", s, Peek()));
    ++i_;
  }
  std::string Scope() const {
    std::string s;
    for (const auto& m : modules_) s += m + "::";
    return s;
  }
  void Annotations() {
    while (!AtEnd() && Peek()[0] == '@') {
      ++i_;
      if (Peek() == "(") {
        while (Next() != ")") {
        }
      }
    }
  }
  void Definition() {
    Annotations();
    const std::string kw = Next();
    if (kw == "module") {
      modules_.push_back(Next());
      Expect("{");
      while (Peek() != "}") Definition();
      Expect("}");
      Expect(";");
      modules_.pop_back();
    } else if (kw == "struct") {
      IdlStruct st;
      st.name = Scope() + Next();
      Expect("{");
      while (Peek() != "}") {
        Annotations();
        IdlType type = TypeSpec();
        for (;;) {
          IdlMember m;
          m.name = Next();
          m.type = type;
          std::vector<std::uint32_t> dims;
          while (Peek() == "[") {
            ++i_;
            dims.push_back(static_cast<std::uint32_t>(std::stoul(Next())));
            Expect("]");
          }
          if (!dims.empty()) {
            IdlType arr;
            arr.kind = IdlType::Kind::kArray;
            arr.element = std::make_shared<IdlType>(type);
            arr.dims = dims;
            m.type = arr;
          }
          st.members.push_back(std::move(m));
          if (Peek() == ",") { ++i_; continue; }
          break;
        }
        Expect(";");
      }
      Expect("}");
      Expect(";");
      (*out_)[st.name] = std::move(st);
    } else if (kw == "const") {
      while (Next() != ";") {
      }
    } else {
      Fail(fmt::format("unsupported definition '{}' (module, struct, const)", kw));
    }
  }
  IdlType TypeSpec() {
    IdlType t;
    std::string w = Next();
    if (w == "unsigned") w = "u" + Next();  // unsigned long -> ulong
    if (w == "long" && Peek() == "long") { ++i_; w = "int64"; }
    if (w == "ulong" && Peek() == "long") { ++i_; w = "uint64"; }
    if (w == "short") w = "int16";
    if (w == "ushort") w = "uint16";
    if (w == "long") w = "int32";
    if (w == "ulong") w = "uint32";
    if (w == "string") {
      t.kind = IdlType::Kind::kString;
      if (Peek() == "<") { ++i_; t.bound = static_cast<std::uint32_t>(std::stoul(Next())); Expect(">"); }
      return t;
    }
    if (w == "sequence") {
      t.kind = IdlType::Kind::kSequence;
      Expect("<");
      t.element = std::make_shared<IdlType>(TypeSpec());
      if (Peek() == ",") { ++i_; t.bound = static_cast<std::uint32_t>(std::stoul(Next())); }
      Expect(">");
      return t;
    }
    if (kPrimitives.count(w)) {
      t.kind = IdlType::Kind::kPrimitive;
      t.primitive = w;
      return t;
    }
    // A scoped name; kept as written, resolved against the schema at decode time.
    std::string name = w == "::" ? "" : w;
    while (Peek() == "::") {
      ++i_;
      name += "::" + Next();
    }
    t.kind = IdlType::Kind::kStruct;
    t.struct_name = name;
    t.primitive = Scope();  // the scope it was written in, for relative names
    return t;
  }

  std::vector<Token> t_;
  std::string file_;
  std::map<std::string, IdlStruct>* out_;
  std::size_t i_ = 0;
  std::vector<std::string> modules_;
};

// ---- Decoding XCDR1: primitives aligned to their size from the payload's start. -----
class CdrReader {
 public:
  CdrReader(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {
    if (n < 4) throw IdlError("payload shorter than its 4-byte encapsulation header");
    if (d[0] != 0 || (d[1] != 0 && d[1] != 1))
      throw IdlError(fmt::format("unsupported encapsulation {:02x}{:02x} (plain CDR expected)", d[0], d[1]));
    little_ = d[1] == 1;
    pos_ = 4;
  }
  template <class T>
  T Read() {
    const std::size_t a = sizeof(T);
    std::size_t rel = pos_ - 4;
    rel = (rel + a - 1) / a * a;
    pos_ = rel + 4;
    if (pos_ + a > n_) throw IdlError(fmt::format("payload truncated at byte {} (size {})", pos_, n_));
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, d_ + pos_, a);
    const bool host_little = true;
    if (little_ != host_little)
      for (std::size_t k = 0; k < a / 2; ++k) std::swap(b[k], b[a - 1 - k]);
    pos_ += a;
    T v;
    std::memcpy(&v, b, a);
    return v;
  }
  std::string ReadString() {
    const auto len = Read<std::uint32_t>();
    if (pos_ + len > n_) throw IdlError(fmt::format("string of {} bytes runs past the payload", len));
    std::string s(reinterpret_cast<const char*>(d_ + pos_), len > 0 ? len - 1 : 0);
    pos_ += len;
    return s;
  }
  std::size_t remaining() const { return n_ - pos_; }
  /// Skips `n` primitives of `size` bytes (aligned as the first), without reading them.
  void Skip(std::size_t size, std::uint64_t n) {
    if (n == 0) return;
    std::size_t rel = pos_ - 4;
    rel = (rel + size - 1) / size * size;
    pos_ = rel + 4;
    if (n > (n_ - std::min(pos_, n_)) / size) throw IdlError(fmt::format("{} items of {} bytes run past the payload at byte {}", n, size, pos_));
    pos_ += static_cast<std::size_t>(n) * size;
  }

 private:
  const std::uint8_t* d_;
  std::size_t n_;
  std::size_t pos_ = 0;
  bool little_ = true;
};

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string ResolveStruct(const IdlSchema& schema, const IdlType& t);

class Decoder {
 public:
  Decoder(const IdlSchema& schema, CdrReader& r, std::size_t max_items)
      : schema_(schema), r_(r), max_items_(max_items) {}

  void Struct(const std::string& name, int indent, std::ostringstream& out) {
    const IdlStruct& st = schema_.Get(name);
    for (const auto& m : st.members) {
      out << std::string(indent, ' ') << m.name << ":";
      Value(m.type, indent, out);
    }
  }

 private:
  std::string Resolve(const IdlType& t) const { return ResolveStruct(schema_, t); }

  std::string Primitive(const std::string& p) {
    if (p == "boolean") return r_.Read<std::uint8_t>() ? "true" : "false";
    if (p == "octet" || p == "uint8") return std::to_string(r_.Read<std::uint8_t>());
    if (p == "char") return Quote(std::string(1, static_cast<char>(r_.Read<std::uint8_t>())));
    if (p == "int8") return std::to_string(r_.Read<std::int8_t>());
    if (p == "int16") return std::to_string(r_.Read<std::int16_t>());
    if (p == "uint16") return std::to_string(r_.Read<std::uint16_t>());
    if (p == "int32") return std::to_string(r_.Read<std::int32_t>());
    if (p == "uint32") return std::to_string(r_.Read<std::uint32_t>());
    if (p == "int64") return std::to_string(r_.Read<std::int64_t>());
    if (p == "uint64") return std::to_string(r_.Read<std::uint64_t>());
    if (p == "float") return fmt::format("{}", r_.Read<float>());
    if (p == "double") return fmt::format("{}", r_.Read<double>());
    throw IdlError("unsupported primitive '" + p + "'");
  }

  // Writes a value after "key:" (scalars on the same line, collections below).
  void Value(const IdlType& t, int indent, std::ostringstream& out) {
    switch (t.kind) {
      case IdlType::Kind::kPrimitive: out << " " << Primitive(t.primitive) << "\n"; return;
      case IdlType::Kind::kString: out << " " << Quote(r_.ReadString()) << "\n"; return;
      case IdlType::Kind::kStruct: out << "\n"; Struct(Resolve(t), indent + 2, out); return;
      case IdlType::Kind::kSequence: {
        const auto n = r_.Read<std::uint32_t>();
        if (n > r_.remaining()) throw IdlError(fmt::format("sequence of {} items runs past the payload", n));
        Items(*t.element, n, indent, out);
        return;
      }
      case IdlType::Kind::kArray: {
        std::uint32_t n = 1;
        for (auto d : t.dims) n *= d;
        Items(*t.element, n, indent, out);
        return;
      }
    }
  }

  void Items(const IdlType& e, std::uint32_t n, int indent, std::ostringstream& out) {
    if (e.kind == IdlType::Kind::kPrimitive || e.kind == IdlType::Kind::kString) {
      out << " [";
      for (std::uint32_t k = 0; k < n; ++k) {
        const std::string v = e.kind == IdlType::Kind::kString ? Quote(r_.ReadString()) : Primitive(e.primitive);
        if (k < max_items_) out << (k ? ", " : "") << v;
      }
      if (n > max_items_) out << ", ...";
      out << "]";
      if (n > max_items_) out << "  # " << n << " items, first " << max_items_ << " shown";
      out << "\n";
      return;
    }
    if (n == 0) {
      out << " []\n";
      return;
    }
    out << "\n";
    for (std::uint32_t k = 0; k < n; ++k) {
      out << std::string(indent, ' ') << "-";
      if (e.kind == IdlType::Kind::kStruct) {
        // First member on the dash's line, the rest aligned under it.
        std::ostringstream inner;
        Struct(Resolve(e), indent + 2, inner);
        std::string s = inner.str();
        out << " " << s.substr(static_cast<std::size_t>(indent + 2));
      } else {
        Value(e, indent + 2, out);
      }
    }
  }

  const IdlSchema& schema_;
  CdrReader& r_;
  std::size_t max_items_;
};

// Resolves a member's struct name against the schema, innermost scope first.
std::string ResolveStruct(const IdlSchema& schema, const IdlType& t) {
  if (schema.Has(t.struct_name)) return t.struct_name;
  std::string scope = t.primitive;
  while (!scope.empty()) {
    if (schema.Has(scope + t.struct_name)) return scope + t.struct_name;
    scope = scope.substr(0, scope.size() - 2);
    const auto k = scope.rfind("::");
    scope = k == std::string::npos ? "" : scope.substr(0, k + 2);
  }
  throw IdlError("unknown type '" + t.struct_name + "' (its IDL is not in the schema)");
}

std::size_t PrimitiveSize(const std::string& p) {
  if (p == "boolean" || p == "octet" || p == "uint8" || p == "char" || p == "int8") return 1;
  if (p == "int16" || p == "uint16") return 2;
  if (p == "int32" || p == "uint32" || p == "float") return 4;
  if (p == "int64" || p == "uint64" || p == "double") return 8;
  throw IdlError("unsupported primitive '" + p + "'");
}

// Walks a payload as the decoder does, without building text: primitive runs are skipped
// in one step, so a 1 MB image costs as much as its header.
class BoundsWalker {
 public:
  BoundsWalker(const IdlSchema& schema, CdrReader& r) : schema_(schema), r_(r) {}

  // "" or the first violation, with the member's path.
  std::string Struct(const std::string& name, const std::string& path) {
    for (const auto& m : schema_.Get(name).members) {
      std::string v = Value(m.type, path.empty() ? m.name : path + "." + m.name);
      if (!v.empty()) return v;
    }
    return "";
  }

 private:
  std::string Value(const IdlType& t, const std::string& path) {
    switch (t.kind) {
      case IdlType::Kind::kPrimitive: r_.Skip(PrimitiveSize(t.primitive), 1); return "";
      case IdlType::Kind::kString: {
        const std::string v = r_.ReadString();
        if (t.bound > 0 && v.size() > t.bound) return fmt::format("{}: a string of {} characters (IDL bound {})", path, v.size(), t.bound);
        return "";
      }
      case IdlType::Kind::kStruct: return Struct(ResolveStruct(schema_, t), path);
      case IdlType::Kind::kSequence: {
        const auto n = r_.Read<std::uint32_t>();
        if (t.bound > 0 && n > t.bound) return fmt::format("{}: {} elements (IDL bound {})", path, n, t.bound);
        if (n > r_.remaining()) throw IdlError(fmt::format("{}: a sequence of {} items runs past the payload", path, n));
        return Items(*t.element, n, path);
      }
      case IdlType::Kind::kArray: {
        std::uint64_t n = 1;
        for (auto d : t.dims) n *= d;
        return Items(*t.element, n, path);
      }
    }
    return "";
  }

  std::string Items(const IdlType& e, std::uint64_t n, const std::string& path) {
    if (e.kind == IdlType::Kind::kPrimitive) {
      r_.Skip(PrimitiveSize(e.primitive), n);
      return "";
    }
    for (std::uint64_t k = 0; k < n; ++k) {
      std::string v = Value(e, fmt::format("{}[{}]", path, k));
      if (!v.empty()) return v;
    }
    return "";
  }

  const IdlSchema& schema_;
  CdrReader& r_;
};

bool TypeHasBounds(const IdlSchema& schema, const IdlType& t, int depth) {
  if (depth > 32) throw IdlError("types nested more than 32 deep");
  switch (t.kind) {
    case IdlType::Kind::kPrimitive: return false;
    case IdlType::Kind::kString: return t.bound > 0;
    case IdlType::Kind::kSequence: return t.bound > 0 || TypeHasBounds(schema, *t.element, depth + 1);
    case IdlType::Kind::kArray: return TypeHasBounds(schema, *t.element, depth + 1);
    case IdlType::Kind::kStruct:
      for (const auto& m : schema.Get(ResolveStruct(schema, t)).members)
        if (TypeHasBounds(schema, m.type, depth + 1)) return true;
      return false;
  }
  return false;
}

}  // namespace

bool IdlSchema::HasBounds(const std::string& struct_name) const {
  for (const auto& m : Get(struct_name).members)
    if (TypeHasBounds(*this, m.type, 0)) return true;
  return false;
}

std::string IdlSchema::CheckBounds(const std::string& struct_name, const std::uint8_t* data, std::size_t size) const {
  CdrReader r(data, size);
  return BoundsWalker(*this, r).Struct(struct_name, "");
}

void IdlSchema::AddFile(const std::string& text, const std::string& file) {
  Parser(Lex(text, file), file, &structs_).Parse();
}

IdlSchema IdlSchema::BuiltIn() {
  IdlSchema s;
  for (int i = 0; i < footfall::msg::kIdlSourceCount; ++i)
    s.AddFile(footfall::msg::kIdlSources[i].text, footfall::msg::kIdlSources[i].path);
  return s;
}

const IdlStruct& IdlSchema::Get(const std::string& struct_name) const {
  auto it = structs_.find(struct_name);
  if (it == structs_.end()) throw IdlError("no IDL struct named '" + struct_name + "'");
  return it->second;
}

std::vector<std::string> IdlSchema::Names() const {
  std::vector<std::string> out;
  for (const auto& [n, s] : structs_) out.push_back(n);
  return out;
}

std::string IdlSchema::DecodeToYaml(const std::string& struct_name, const std::uint8_t* data,
                                    std::size_t size, std::size_t max_items) const {
  CdrReader r(data, size);
  std::ostringstream out;
  Decoder(*this, r, max_items).Struct(struct_name, 0, out);
  return out.str();
}

}  // namespace footfall::runtime
