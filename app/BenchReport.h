#pragma once
/// The benchmark report: bench.md (the table beside the paper's reported numbers) and
/// bench.png (a bar chart drawn with QPainter). Needs a QGuiApplication (offscreen is fine).
#include "core/episode/BenchTable.h"

#include <QString>

namespace adarpg::cli {

/// Writes `dir`/bench.md and `dir`/bench.png, each atomically. Throws adarpg::Error("bench", ...).
void writeBenchReport(const BenchResult& result, const QString& dir);

} // namespace adarpg::cli
