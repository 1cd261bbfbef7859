#pragma once
/// \file
/// The 14 CFR 25.629 envelope and flutter boundary (study/envelope.hpp) as files: the JSON of
/// `brace envelope` (rules, design speeds, corners, the dense required boundary every 500 ft,
/// the required speeds and the flutter points of every curve, the minimum margin, reuse and
/// times; SI with knots and feet beside) and its CSV (one row per curve and altitude). Units as
/// the keys say (m, ft, m/s, kt, kg, Hz).

#include <nlohmann/json.hpp>

#include "brace/io/results/results.hpp"
#include "brace/study/envelope.hpp"

namespace brace::io {

/// The JSON of a run with its options (the Mach limit and quantum and the PK sweep it used);
/// without provenance (the caller adds it).
[[nodiscard]] nlohmann::json envelope_to_json(const study::FlutterEnvelopeResult& r,
                                              const study::FlutterEnvelopeOptions& options);
/// curve, case, fuel_kg, requirement, altitude, ..., margin, status, aero_valid, note.
[[nodiscard]] CsvWriter envelope_csv(const study::FlutterEnvelopeResult& r);

}  // namespace brace::io
