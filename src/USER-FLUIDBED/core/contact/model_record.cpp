// Text record of the contact-model settings and coefficients; see model_record.h.
#include "contact/model_record.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "contact/model_options.h"

namespace fluidbed {
namespace contact {

namespace {

struct Word {
  std::string key, value;
};

// Splits text into key=value words; false with message for a malformed or repeated word.
bool split_words(const std::string &text, std::vector<Word> &words, std::string &message) {
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    const std::size_t eq = word.find('=');
    if (eq == std::string::npos || eq == 0) {
      message = "'" + word + "' is not a key=value word";
      return false;
    }
    Word w{word.substr(0, eq), word.substr(eq + 1)};
    if (w.value.empty()) {
      message = "missing value for '" + w.key + "'";
      return false;
    }
    for (const Word &seen : words)
      if (seen.key == w.key) {
        message = "'" + w.key + "' is given twice";
        return false;
      }
    words.push_back(w);
  }
  return true;
}

// The first of the n keys that no word has, or nullptr.
const char *first_missing(const std::vector<Word> &words, const char *const *keys, int n) {
  for (int k = 0; k < n; k++) {
    bool found = false;
    for (const Word &w : words) found |= w.key == keys[k];
    if (!found) return keys[k];
  }
  return nullptr;
}

std::string number(double value) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, r.ptr);
}

bool parse_number(const std::string &text, double &value) {
  const char *end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, value);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(value);
}

}  // namespace

std::string encode_settings(const ContactSettings &s) {
  const ModelOptions &o = s.options;
  return std::string("damping_prefactor=") + (o.normal_damping_prefactor == 6.0 ? "6" : "8") +
         " tangential=" + (o.tangential == TangentialModel::Mindlin ? "mindlin" : "langston") +
         " lever=" + (o.lever == LeverConvention::LammpsGranular ? "lammps" : "contact") +
         " advance=" + (s.advance ? "yes" : "no");
}

bool decode_settings(const std::string &text, ContactSettings &settings, std::string &message) {
  message.clear();
  std::vector<Word> words;
  if (!split_words(text, words, message)) return false;
  ContactSettings s;
  static const char *const kKeys[] = {"damping_prefactor", "tangential", "lever", "advance"};
  if (const char *key = first_missing(words, kKeys, 4)) {
    message = std::string("missing setting '") + key + "'";
    return false;
  }
  for (const Word &w : words) {
    if (w.key == "advance") {
      if (w.value != "yes" && w.value != "no") {
        message = "advance must be yes or no, not '" + w.value + "'";
        return false;
      }
      s.advance = w.value == "yes";
      continue;
    }
    if (!parse_model_option(w.key, w.value, s.options, message)) {
      message = "unknown setting '" + w.key + "' (expected damping_prefactor, tangential, lever, advance)";
      return false;
    }
    if (!message.empty()) return false;
  }
  settings = s;
  return true;
}

std::string encode_coefficients(const InteractionCoefficients &coefficients) {
  InteractionCoefficients c = coefficients;
  std::string out;
  for (int k = 0; k < kNumCoefficients; k++) {
    if (k) out += ' ';
    out += std::string(kCoefficientNames[k]) + "=" + number(*coefficient_by_name(c, kCoefficientNames[k]));
  }
  return out;
}

bool decode_coefficients(const std::string &text, InteractionCoefficients &coefficients,
                         std::string &message) {
  message.clear();
  std::vector<Word> words;
  if (!split_words(text, words, message)) return false;
  InteractionCoefficients c;
  for (const Word &w : words) {
    double *slot = coefficient_by_name(c, w.key);
    if (!slot) {
      message = "unknown coefficient '" + w.key + "' (expected E nu mu_s c_n c_t mu_r)";
      return false;
    }
    if (!parse_number(w.value, *slot)) {
      message = "invalid value '" + w.value + "' of coefficient '" + w.key + "' (not a finite number)";
      return false;
    }
  }
  if (const char *name = first_missing(words, kCoefficientNames, kNumCoefficients)) {
    message = std::string("missing coefficient '") + name + "'";
    return false;
  }
  if (const char *bad = invalid_coefficient(c)) {
    message = std::string("invalid value of coefficient '") + bad + "' (E > 0, 0 <= nu < 0.5, others >= 0)";
    return false;
  }
  coefficients = c;
  return true;
}

}  // namespace contact
}  // namespace fluidbed
