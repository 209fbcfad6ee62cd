// Options: legacy defaults and the zero-means-default rules (legacy conmin.f [50], and the
// CONTROL PARAMETERS block of legacy-output.txt), setting by legacy name, the substitution list.
#include <gtest/gtest.h>

#include <algorithm>
#include <conmin/conmin.hpp>
#include <stdexcept>
#include <string>

namespace {

conmin::Solver started(conmin::Options o, int ndv = 2) {
  conmin::Solver s({ndv, 1, std::vector<double>(static_cast<std::size_t>(ndv), 1.0), {}, {}, {}},
                   o);
  s.next();  // initial evaluation request: the defaults are applied
  s.set_values(2.0, std::vector<double>{-1.0});
  s.next();  // DABFUN is fixed after the first evaluation
  return s;
}

TEST(Defaults, LegacySingleLiteralsWhenZero) {
  const auto s = started({});
  const auto& e = s.effective_options();
  EXPECT_EQ(e.itrm, 3);
  EXPECT_EQ(e.itmax, 20);
  EXPECT_EQ(e.icndir, 3);  // NDV+1
  EXPECT_EQ(e.delfun, static_cast<double>(0.0001f));
  EXPECT_EQ(e.ct, static_cast<double>(-0.1f));  // -0.100000001490116 (legacy README)
  EXPECT_EQ(e.ctmin, static_cast<double>(0.004f));
  EXPECT_EQ(e.ctl, static_cast<double>(-0.01f));
  EXPECT_EQ(e.ctlmin, static_cast<double>(0.001f));
  EXPECT_EQ(e.theta, 1.0);
  EXPECT_EQ(e.fdch, 0.0099999997764825820922851562);  // the single 0.01 (legacy README)
  EXPECT_EQ(e.fdchm, static_cast<double>(0.01f));
  EXPECT_EQ(e.abobj1, static_cast<double>(0.1f));
  EXPECT_EQ(e.dabfun, static_cast<double>(0.001f) * 2.0);  // 0.001*|OBJ0|
}

TEST(Defaults, DoubleConstantsMode) {
  conmin::Options o;
  o.constants = conmin::Constants::double_literals;
  const auto s = started(o);
  EXPECT_EQ(s.effective_options().fdch, 0.01);
  EXPECT_EQ(s.effective_options().ct, -0.1);
  EXPECT_EQ(s.effective_options().delfun, 0.0001);
}

TEST(Defaults, NonZeroValuesKeptAndCtMadeNegative) {
  conmin::Options o;
  o.ct = 0.05;       // CT = -ABS(CT)
  o.ctmin = -0.002;  // CTMIN = ABS(CTMIN)
  o.delfun = 1e-6;
  o.icndir = -1;  // only 0 means default for ICNDIR
  const auto s = started(o);
  EXPECT_EQ(s.effective_options().ct, -0.05);
  EXPECT_EQ(s.effective_options().ctmin, 0.002);
  EXPECT_EQ(s.effective_options().delfun, 1e-6);
  EXPECT_EQ(s.effective_options().icndir, -1);
}

TEST(Defaults, DabfunFlooredAt1e10) {
  conmin::Solver s({1, 0, {1.0}, {}, {}, {}}, {});
  s.next();
  s.set_values(0.0, {});
  s.next();
  EXPECT_EQ(s.effective_options().dabfun, 1e-10);
}

TEST(Substitutions, ListEachLegacyDefault) {
  conmin::Options o;
  o.delfun = -1.0;  // the legacy code silently uses 0.0001
  o.phi = 7.0;      // PHI is internal: ignored
  const auto s = started(o);
  const auto& subs = s.substitutions();
  auto find = [&](const std::string& name) {
    return std::find_if(subs.begin(), subs.end(), [&](const auto& x) { return x.name == name; });
  };
  ASSERT_NE(find("DELFUN"), subs.end());
  EXPECT_EQ(find("DELFUN")->given, -1.0);
  EXPECT_EQ(find("DELFUN")->used, static_cast<double>(0.0001f));
  ASSERT_NE(find("PHI"), subs.end());
  EXPECT_EQ(find("PHI")->used, 5.0);
  ASSERT_NE(find("DABFUN"), subs.end());
  EXPECT_EQ(find("ITMAX")->used, 20.0);
}

TEST(SetByName, LegacyNamesCaseInsensitive) {
  conmin::Options o;
  conmin::set_by_name(o, "DELFUN", 1e-5);
  conmin::set_by_name(o, "itmax", 77);
  conmin::set_by_name(o, "Nfdg", 2);
  conmin::set_by_name(o, "CONSTANTS", 1);
  EXPECT_EQ(o.delfun, 1e-5);
  EXPECT_EQ(o.itmax, 77);
  EXPECT_EQ(o.nfdg, 2);
  EXPECT_EQ(o.constants, conmin::Constants::double_literals);
  EXPECT_EQ(conmin::get_by_name(o, "ITMAX"), 77.0);
  conmin::set_constants_by_name(o, "legacy");
  EXPECT_EQ(o.constants, conmin::Constants::single_literals);
  EXPECT_EQ(conmin::option_names().size(), 25u);
}

TEST(SetByName, UnknownNameRejectedNamingIt) {
  conmin::Options o;
  try {
    conmin::set_by_name(o, "DELFUNX", 1.0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DELFUNX"), std::string::npos);
  }
  EXPECT_THROW(conmin::set_by_name(o, "ITMAX", 1.5), std::invalid_argument);
  EXPECT_THROW(conmin::set_constants_by_name(o, "quad"), std::invalid_argument);
  EXPECT_THROW(conmin::get_by_name(o, "FOO"), std::invalid_argument);
}

TEST(Setup, InconsistentSizesRejected) {
  EXPECT_THROW(conmin::Solver({2, 0, {1.0}, {}, {}, {}}, {}), std::invalid_argument);
  EXPECT_THROW(conmin::Solver({0, 0, {}, {}, {}, {}}, {}), std::invalid_argument);
  EXPECT_THROW(conmin::Solver({1, 0, {1.0}, {0.0}, {}, {}}, {}), std::invalid_argument);
  conmin::Options o;
  o.nfdg = 3;
  EXPECT_THROW(conmin::Solver({1, 0, {1.0}, {}, {}, {}}, o), std::invalid_argument);
}

// LINOBJ with no constraints and no bounds: the legacy code declares the problem unbounded and
// returns at once without any request.
TEST(Termination, LinearObjectiveWithoutConstraints) {
  conmin::Options o;
  o.linobj = 1;
  conmin::Solver s({1, 0, {1.0}, {}, {}, {}}, o);
  EXPECT_EQ(s.next(), conmin::Request::finished);
  EXPECT_EQ(s.reason(), conmin::TerminationReason::linear_unconstrained);
}

// OBJ <= -1e40 on entry: unbounded.
TEST(Termination, UnboundedObjective) {
  conmin::Solver s({1, 0, {1.0}, {}, {}, {}}, {});
  ASSERT_EQ(s.next(), conmin::Request::evaluate);
  s.set_values(-2e40, {});
  EXPECT_EQ(s.next(), conmin::Request::finished);
  EXPECT_EQ(s.reason(), conmin::TerminationReason::unbounded_objective);
}

}  // namespace
