// Text record of the contact-model settings and coefficients for restart files of
// pair fluidbed/hertz/ellipsoid (no LAMMPS headers: the adapter writes and reads the strings and
// turns a returned message into an error). Every value is a named key=value word, so a record does
// not depend on the layout of the C++ structs and a wrong or damaged one is reported by name.
//
//   settings:      damping_prefactor=8 tangential=langston lever=contact advance=yes
//   coefficients:  E=5000000 nu=0.3 mu_s=0.3 c_n=0.2 c_t=0.2 mu_r=0
//
// Numbers are written in the shortest form that reads back to the same double (std::to_chars), so
// that a decoded record is bitwise the encoded one.
#pragma once

#include <string>

#include "contact/hertz_mindlin.h"

namespace fluidbed {
namespace contact {

// The pair settings that change results: the model options and whether pairs apart are skipped by
// conservative advancement (pair_style keyword advance). simd and profile do not change results.
struct ContactSettings {
  ModelOptions options;
  bool advance = true;
};

// Restart layout of the pair (see pair_fluidbed_hertz_ellipsoid.cpp): the double kRecordMarker,
// the int kRecordVersion, then length-prefixed records. Files of the old binary layout start with
// the damping prefactor (6.0 or 8.0), which is never negative.
constexpr double kRecordMarker = -1.0;
constexpr int kRecordVersion = 1;

std::string encode_settings(const ContactSettings &settings);
// Fills settings from text; false with message for a word that is not key=value, an unknown key,
// a key given twice or missing, or an invalid value.
bool decode_settings(const std::string &text, ContactSettings &settings, std::string &message);

std::string encode_coefficients(const InteractionCoefficients &coefficients);
// The six coefficients of kCoefficientNames, each once, finite and valid (invalid_coefficient).
bool decode_coefficients(const std::string &text, InteractionCoefficients &coefficients,
                         std::string &message);

}  // namespace contact
}  // namespace fluidbed
