#pragma once
/// Code in a model's Markdown reply: fenced blocks (``` or ~~~, three or more).
#include <optional>
#include <string>

namespace adarpg {

/// The policy code of `markdown`: its Python block (```python, ```py, ```python3), or its
/// unlabelled block when there is no Python one; the longest when there are several. A fence
/// left open at the end counts up to the end. nullopt when the reply has no such block.
std::optional<std::string> extractPythonCode(const std::string& markdown);

} // namespace adarpg
