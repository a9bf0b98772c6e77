// Restart record of the contact-model settings and coefficients (core/contact/model_record.h):
// encode/decode round trips bitwise, and every malformed record is refused with a message that
// names the offending word.
#include "contact/model_options.h"
#include "contact/model_record.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace ct = fluidbed::contact;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

ct::InteractionCoefficients awkward_coefficients() {
  ct::InteractionCoefficients c;
  c.youngs_modulus = 1.0 / 3.0 * 7e10;                      // no short decimal form
  c.poisson_ratio = std::nextafter(0.3, 0.0);               // one ulp below 0.3
  c.friction = 0.1 + 0.2;                                   // 0.30000000000000004
  c.normal_damping = std::numeric_limits<double>::denorm_min();
  c.tangential_damping = 2.2250738585072014e-308;           // smallest normal
  c.rolling_friction = -0.0;                                // negative zero (>= 0 holds)
  return c;
}

std::string decode_error_settings(const std::string &text) {
  ct::ContactSettings s;
  std::string message;
  EXPECT_FALSE(ct::decode_settings(text, s, message)) << text;
  return message;
}

std::string decode_error_coefficients(const std::string &text) {
  ct::InteractionCoefficients c;
  std::string message;
  EXPECT_FALSE(ct::decode_coefficients(text, c, message)) << text;
  return message;
}

}  // namespace

TEST(ContactModelRecord, SettingsRoundTripEveryCombination)
{
  for (double prefactor : {6.0, 8.0})
    for (auto tangential : {ct::TangentialModel::Langston, ct::TangentialModel::Mindlin})
      for (auto lever : {ct::LeverConvention::ContactPoint, ct::LeverConvention::LammpsGranular})
        for (bool advance : {true, false}) {
          ct::ContactSettings in;
          in.options.normal_damping_prefactor = prefactor;
          in.options.tangential = tangential;
          in.options.lever = lever;
          in.advance = advance;
          const std::string text = ct::encode_settings(in);
          ct::ContactSettings out;
          out.options.normal_damping_prefactor = 1.0;  // anything: decode must set every field
          out.advance = !advance;
          std::string message;
          ASSERT_TRUE(ct::decode_settings(text, out, message)) << text << ": " << message;
          EXPECT_TRUE(message.empty());
          EXPECT_TRUE(same_bits(out.options.normal_damping_prefactor, prefactor)) << text;
          EXPECT_EQ(out.options.tangential, tangential) << text;
          EXPECT_EQ(out.options.lever, lever) << text;
          EXPECT_EQ(out.advance, advance) << text;
        }
}

TEST(ContactModelRecord, SettingsTextIsNamed)
{
  ct::ContactSettings s;
  EXPECT_EQ(ct::encode_settings(s), "damping_prefactor=8 tangential=langston lever=contact advance=yes");
  // order and spacing of the words do not matter
  std::string message;
  ASSERT_TRUE(ct::decode_settings("  advance=no\tlever=lammps tangential=mindlin damping_prefactor=6 ", s, message))
      << message;
  EXPECT_EQ(s.options.normal_damping_prefactor, 6.0);
  EXPECT_EQ(s.options.tangential, ct::TangentialModel::Mindlin);
  EXPECT_EQ(s.options.lever, ct::LeverConvention::LammpsGranular);
  EXPECT_FALSE(s.advance);
}

TEST(ContactModelRecord, CoefficientsRoundTripBitwise)
{
  const ct::InteractionCoefficients in = awkward_coefficients();
  const std::string text = ct::encode_coefficients(in);
  // the six names in documentation order, one key=value word each
  std::string expect_keys, got_keys;
  for (const char *name : ct::kCoefficientNames) expect_keys += std::string(name) + "= ";
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find(' ', at), text.size());
    got_keys += text.substr(at, text.find('=', at) + 1 - at) + " ";
    at = end + 1;
  }
  EXPECT_EQ(got_keys, expect_keys) << text;
  ct::InteractionCoefficients out;
  std::string message;
  ASSERT_TRUE(ct::decode_coefficients(text, out, message)) << text << ": " << message;
  EXPECT_TRUE(same_bits(out.youngs_modulus, in.youngs_modulus)) << text;
  EXPECT_TRUE(same_bits(out.poisson_ratio, in.poisson_ratio)) << text;
  EXPECT_TRUE(same_bits(out.friction, in.friction)) << text;
  EXPECT_TRUE(same_bits(out.normal_damping, in.normal_damping)) << text;
  EXPECT_TRUE(same_bits(out.tangential_damping, in.tangential_damping)) << text;
  EXPECT_TRUE(same_bits(out.rolling_friction, in.rolling_friction)) << text;
}

TEST(ContactModelRecord, CoefficientsRoundTripRandomBits)
{
  // pseudo-random doubles in the valid ranges, many magnitudes: decode(encode(c)) == c bit for bit
  unsigned long long state = 88172645463325252ull;
  auto next = [&]() {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return static_cast<double>(state >> 11) * 0x1.0p-53;  // [0, 1)
  };
  for (int n = 0; n < 2000; n++) {
    ct::InteractionCoefficients in;
    in.youngs_modulus = std::ldexp(0.5 + next(), static_cast<int>(next() * 80) - 20);
    in.poisson_ratio = 0.5 * next();
    in.friction = next() * 2;
    in.normal_damping = std::ldexp(next(), -static_cast<int>(next() * 40));
    in.tangential_damping = next();
    in.rolling_friction = std::ldexp(next(), -static_cast<int>(next() * 30));
    ct::InteractionCoefficients out;
    std::string message;
    const std::string text = ct::encode_coefficients(in);
    ASSERT_TRUE(ct::decode_coefficients(text, out, message)) << text << ": " << message;
    ASSERT_TRUE(same_bits(out.youngs_modulus, in.youngs_modulus) && same_bits(out.poisson_ratio, in.poisson_ratio) &&
                same_bits(out.friction, in.friction) && same_bits(out.normal_damping, in.normal_damping) &&
                same_bits(out.tangential_damping, in.tangential_damping) &&
                same_bits(out.rolling_friction, in.rolling_friction))
        << text;
  }
}

TEST(ContactModelRecord, SettingsErrorsNameTheWord)
{
  const std::string ok = " tangential=langston lever=contact advance=yes";
  EXPECT_NE(decode_error_settings("damping_prefactor=8 tangential=langston lever=contact advance=yes colour=red")
                .find("unknown setting 'colour'"), std::string::npos);
  EXPECT_NE(decode_error_settings("damping_prefactor=7" + ok).find("damping_prefactor must be 8"), std::string::npos);
  EXPECT_NE(decode_error_settings("damping_prefactor=8 tangential=hooke lever=contact advance=yes")
                .find("tangential must be langston or mindlin, not 'hooke'"), std::string::npos);
  EXPECT_NE(decode_error_settings("damping_prefactor=8 tangential=langston lever=centre advance=yes")
                .find("lever must be contact or lammps, not 'centre'"), std::string::npos);
  EXPECT_NE(decode_error_settings("damping_prefactor=8 tangential=langston lever=contact advance=1")
                .find("advance must be yes or no, not '1'"), std::string::npos);
  EXPECT_NE(decode_error_settings("damping_prefactor=8 tangential=langston lever=contact")
                .find("missing setting 'advance'"), std::string::npos);
  EXPECT_NE(decode_error_settings("damping_prefactor=" + ok).find("missing value for 'damping_prefactor'"),
            std::string::npos);
  EXPECT_NE(decode_error_settings("damping_prefactor 8" + ok).find("'damping_prefactor' is not a key=value word"),
            std::string::npos);
  EXPECT_NE(decode_error_settings("damping_prefactor=8 damping_prefactor=6" + ok).find("given twice"),
            std::string::npos);
  EXPECT_NE(decode_error_settings("").find("missing setting 'damping_prefactor'"), std::string::npos);
}

TEST(ContactModelRecord, CoefficientsErrorsNameTheWord)
{
  const std::string rest = " nu=0.3 mu_s=0.3 c_n=0.2 c_t=0.2 mu_r=0";
  EXPECT_NE(decode_error_coefficients("E=1e7" + rest + " mu_x=1").find("unknown coefficient 'mu_x'"),
            std::string::npos);
  EXPECT_NE(decode_error_coefficients("E=1e7 nu=0.3 mu_s=0.3 c_n=0.2 c_t=0.2").find("missing coefficient 'mu_r'"),
            std::string::npos);
  EXPECT_NE(decode_error_coefficients("E=" + rest).find("missing value for 'E'"), std::string::npos);
  for (const char *bad : {"1e7x", "ten", "inf", "nan", "1e400", "+1e7", "0x10"})
    EXPECT_NE(decode_error_coefficients(std::string("E=") + bad + rest).find("invalid value '"), std::string::npos)
        << bad;
  EXPECT_NE(decode_error_coefficients("E=-1" + rest).find("invalid value of coefficient 'E'"), std::string::npos);
  EXPECT_NE(decode_error_coefficients("E=1e7 nu=0.5 mu_s=0.3 c_n=0.2 c_t=0.2 mu_r=0")
                .find("invalid value of coefficient 'nu'"), std::string::npos);
  EXPECT_NE(decode_error_coefficients("E=1e7 E=2e7" + rest).find("'E' is given twice"), std::string::npos);
  EXPECT_NE(decode_error_coefficients("=1" + rest).find("is not a key=value word"), std::string::npos);
  // a failed decode leaves the coefficients as they were
  ct::InteractionCoefficients c;
  c.youngs_modulus = 42.0;
  std::string message;
  EXPECT_FALSE(ct::decode_coefficients("E=1e7", c, message));
  EXPECT_EQ(c.youngs_modulus, 42.0);
}
