#pragma once
/// The host's half of the sandbox protocol for one policy: the first message (mode, code,
/// seed, limits and the skill table), then the child's JSON lines read one by one and
/// answered, with every host-side limit enforced. Only PolicyRunner.cpp includes this.
#include "core/policy/PolicyRunner.h"

#include <QString>

#include <string>

namespace adarpg::sandbox {

/// Runs the sandbox's static check of `code` with `python`. Finished: the code may run;
/// Rejected: `issues` says why; anything else: it could not be checked.
PolicyResult checkInSandbox(const QString& python, const std::string& code, const PolicyLimits& limits);

/// Checks and runs `code` with `python`, feeding each skill call through `gate` (may be
/// null) to `skills`.
PolicyResult runInSandbox(const QString& python, const std::string& code, const PolicyLimits& limits,
                          SkillHandler& skills, StepGate* gate);

} // namespace adarpg::sandbox
