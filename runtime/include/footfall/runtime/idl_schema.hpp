// A reader for the IDL subset Footfall's types use (modules, @final structs, primitives,
// strings, bounded and unbounded sequences, fixed arrays, scoped names), and a decoder of
// XCDR1 (plain CDR) samples of those types into YAML text.
//
// `footfall topic echo` uses it to print samples of any type it has the IDL of, without
// generated code and without trusting the sender's type object: the schema is the IDL
// compiled into the tool (idl/), or files given on the command line.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace footfall::runtime {

class IdlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IdlType {
  enum class Kind { kPrimitive, kString, kSequence, kArray, kStruct };
  Kind kind = Kind::kPrimitive;
  std::string primitive;  ///< kPrimitive: boolean, octet, char, int8..uint64, float, double
  std::string struct_name; ///< kStruct: fully qualified (a::b::C)
  std::shared_ptr<IdlType> element;  ///< kSequence, kArray
  std::vector<std::uint32_t> dims;   ///< kArray: sizes, outermost first
  std::uint32_t bound = 0;           ///< kString, kSequence: 0 = unbounded
};

struct IdlMember {
  std::string name;
  IdlType type;
};

struct IdlStruct {
  std::string name;  ///< fully qualified
  std::vector<IdlMember> members;
};

class IdlSchema {
 public:
  /// Parses one file's text; `file` names it in errors. Includes are not followed: add
  /// every file (order does not matter; names are resolved at decode time).
  void AddFile(const std::string& text, const std::string& file);
  /// All IDL compiled into the runtime (idl/).
  static IdlSchema BuiltIn();

  bool Has(const std::string& struct_name) const { return structs_.count(struct_name) > 0; }
  const IdlStruct& Get(const std::string& struct_name) const;
  std::vector<std::string> Names() const;

  /// Decodes one serialized payload (with its 4-byte encapsulation header) of type
  /// `struct_name` into YAML. Sequences of more than `max_items` primitives are cut with
  /// a note. Throws IdlError on a truncated or malformed payload.
  /// True if `struct_name`, or a struct inside it, has a bounded sequence or string.
  bool HasBounds(const std::string& struct_name) const;
  /// The first member of one serialized `struct_name` payload (with its encapsulation
  /// header) that exceeds its IDL bound, as "steps: 10000 elements (IDL bound 8)", or ""
  /// if none does. Generated CDR code does not check bounds when it reads, so a reader
  /// from the network checks here first. Throws IdlError on a truncated or malformed payload.
  std::string CheckBounds(const std::string& struct_name, const std::uint8_t* data, std::size_t size) const;
  std::string DecodeToYaml(const std::string& struct_name, const std::uint8_t* data, std::size_t size,
                           std::size_t max_items = 32) const;

 private:
  std::map<std::string, IdlStruct> structs_;
};

}  // namespace footfall::runtime
