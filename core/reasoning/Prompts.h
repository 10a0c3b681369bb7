#pragma once
/// The method's two prompts, plain text files a user can edit: part description and code
/// generation. Each file has a `[system]` section and a `[user]` template whose
/// placeholders {instruction}, {part_name} and {part_description} are filled per request.
#include <map>
#include <string>

namespace adarpg {

struct Prompt {
  std::string system;
  std::string user; ///< template
};

struct PromptSet {
  Prompt partDescription;
  Prompt codeGeneration;
};

/// Reads `dir`/part_description.txt and `dir`/code_generation.txt, or the embedded copies
/// when `dir` is empty. Throws adarpg::Error("config", ...) naming a missing or malformed file.
PromptSet loadPrompts(const std::string& dir = {});

/// Parses one prompt file's text; throws adarpg::Error("config", ...) naming `origin`.
Prompt parsePrompt(const std::string& text, const std::string& origin);

/// Replaces each {name} of `values` in `tmpl`; other braces (code examples) are left alone.
std::string fillPrompt(std::string tmpl, const std::map<std::string, std::string>& values);

} // namespace adarpg
