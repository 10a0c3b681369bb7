#pragma once
/// The text of a policy file, decided once where its bytes come in: decoded as Python would
/// read the file (a UTF-8 byte-order mark, a PEP 263 coding line on line 1 or 2, else UTF-8)
/// into UTF-8, or refused with the byte offset that cannot be read. Everything after this
/// (the record, the sandbox, the console) sees valid UTF-8 only.
#include <string>
#include <string_view>

namespace adarpg {

/// The policy file's bytes as UTF-8 text. A leading UTF-8 byte-order mark is dropped; a
/// coding line may name UTF-8, Latin-1 (ISO-8859-1), Windows-1252 or ASCII. Throws
/// Error("config", "<origin>: ...") naming the byte offset and line of the first byte that
/// the declared (or default UTF-8) encoding cannot read, or the coding line's unknown name.
std::string decodePolicySource(std::string_view bytes, const std::string& origin);

} // namespace adarpg
