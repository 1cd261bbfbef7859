#pragma once
/// \file
/// The 14 CFR 25.629 envelope and flutter boundary (study/envelope.hpp, sbw/flutter_envelope.hpp) as files: the JSON of
/// `brace envelope` (rules, design speeds, corners, the dense required boundary every 500 ft,
/// the required speeds and the flutter points of every curve, the minimum margin, reuse and
/// times; SI with knots and feet beside) and its CSV (one row per curve and altitude). Units as
/// the keys say (m, ft, m/s, kt, kg, Hz).

#include <nlohmann/json.hpp>

#include "brace/io/results/results.hpp"
#include "brace/sbw/flutter_envelope.hpp"

namespace brace::io {

/// The two files of a run with its options (the Mach limit and quantum and the PK sweep it used):
/// the JSON without provenance (the caller adds it) and the CSV (curve, case, fuel_kg,
/// requirement, altitude, ..., margin, status, aero_valid, note; one row per curve and altitude).
struct EnvelopeFiles {
  nlohmann::json json;
  CsvWriter csv;
};
[[nodiscard]] EnvelopeFiles envelope_files(const sbw::FlutterEnvelopeResult& r,
                                           const sbw::FlutterEnvelopeOptions& options);

}  // namespace brace::io
