#pragma once
// Strict number parsing: one rule for every number skyherd reads (scenario
// and sweep YAML, --set overrides, every CSV reader, command-line values).
//
// The grammar is the YAML 1.2 core schema's, decimal only, the whole text
// and nothing else (no spaces, no second sign, no hexadecimal, no trailing
// characters):
//   integer: [-+]? [0-9]+
//   real:    [-+]? ( [0-9]+ ( . [0-9]* )? | . [0-9]+ ) ( [eE] [-+]? [0-9]+ )?
// The non-finite spellings (YAML's .inf, -.inf, .nan and C's inf, nan,
// infinity, any case, signed) are recognised as such so that a message can
// say "not a finite number"; they are never accepted as a value.
#include <cstdint>
#include <string>
#include <string_view>

namespace skyherd {

enum class NumberSyntax {
  None,     // not a number: "", "+-1", "0x10", "1,5", " 1", "abc"
  Integer,  // [-+]? [0-9]+
  Real,     // a decimal with a point or an exponent
  NonFinite,
};

// The class of text under the grammar above.
NumberSyntax number_syntax(std::string_view text);

enum class NumberStatus {
  Ok,
  NotANumber,  // NumberSyntax::None (for the integer parsers also Real)
  NotFinite,   // NumberSyntax::NonFinite
  OutOfRange,  // a valid spelling whose value does not fit (1e999, 2^64, -1 unsigned)
};

// A finite double (an integer or a real); *out is set only on Ok.
NumberStatus parse_real(std::string_view text, double* out);
// A decimal integer in the range of the type; a Real spelling (14.0, 1e3)
// is NotANumber. parse_unsigned: a '-' sign is OutOfRange.
NumberStatus parse_integer(std::string_view text, std::int64_t* out);
NumberStatus parse_unsigned(std::string_view text, std::uint64_t* out);

// What a seed is, for messages: "an integer from 0 to 18446744073709551615".
extern const char* const kSeedAllowed;

// A seed: a decimal integer 0..2^64-1 (the scenario's `seed`, a sweep's
// `seed` and `seeds`, the CLI's --seed). Throws InputError with key `key`
// (e.g. "--seed") and no location when text is anything else: negative,
// 2^64 or more, hexadecimal, empty, a real.
std::uint64_t parse_seed(std::string_view text, const std::string& key = "--seed");

}  // namespace skyherd
