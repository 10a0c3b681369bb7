#pragma once
/// Text that others control (a policy's messages, a model's reply, a file's contents or name)
/// made safe for the two places it ends up: JSON records, which need valid UTF-8, and an
/// operator's terminal or log panel, where control sequences (ESC, CR, OSC 52) would act
/// instead of being read.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace adarpg {

/// The byte offset of the first byte of `text` that does not begin a well-formed UTF-8
/// sequence (overlong forms, surrogates and code points past U+10FFFF included); none when
/// the whole text is valid.
std::optional<std::size_t> invalidUtf8At(std::string_view text);

/// `text` with every ill-formed UTF-8 sequence replaced by U+FFFD, valid text unchanged.
std::string validUtf8(std::string_view text);

/// `text` as it may be printed to a terminal: control characters (C0 but newline and tab when
/// `keepNewlines`, DEL, C1), bidirectional overrides and invalid bytes are written as visible
/// escapes (`\e`, `\r`, `\x07`, `\u202e`, `\xff`), and a backslash stays a backslash, so what
/// is printed is read, never obeyed. Every human-readable output of text from a policy, a
/// model or a file goes through this.
std::string printable(std::string_view text, bool keepNewlines = false);

} // namespace adarpg
