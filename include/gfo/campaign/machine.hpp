// The "machine" object of results.json: what ran the campaign, so that results from different
// machines, compilers or commits are never compared unknowingly.
//
// Fields: cpu_model (/proc/cpuinfo), cores (std::thread::hardware_concurrency), memory_bytes
// (/proc/meminfo), os (/etc/os-release PRETTY_NAME), kernel (uname), compiler (__VERSION__),
// compiler_flags and build_type (as CMake configured them), libraries (versions compiled in),
// gfobench_commit and gfobench_dirty (git run now against the source folder compiled in;
// "unknown" and null when git or the folder is missing),
// executable_fingerprint (FNV-1a of the file holding gfobench's code, the running program or
// the shared object it is linked into, such as the Python module: equal for the same build) and
// date (UTC, ISO 8601), host (gethostname). Anything that cannot be read is "unknown" rather than
// an error.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <gfo/campaign/results.hpp>

namespace gfo::campaign {

nlohmann::json machine_info();

// This host's name (gethostname), "unknown" if it cannot be read.
std::string host_name();

// What makes timings on this host comparable or not, for results.json's "machines" list:
// {host, cpu_model, cores, memory_bytes, os, kernel}, read as machine_info reads them.
nlohmann::json host_description();

// A warning when the trials of `results` ran on more than one machine, a machine being a
// (cpu_model, cores) pair of results.machines (a host without a description counts as a
// machine of its own): their timings are not comparable. nullopt for one machine, or for
// trials that do not say where they ran.
std::optional<std::string> mixed_machines_warning(const ResultSet& results);

// FNV-1a (64 bits, hex) of the file holding gfobench's code (/proc/self/exe for a program, the
// shared object for a library loaded at run time): the identity of the build that is running.
std::string executable_fingerprint();

}  // namespace gfo::campaign
