// Case files that can be copied: the case.json that `propopt reproduce` writes for a variant
// (its hypothesis and fitted values set by typed edits, recorded in the case's JSON) is read back
// from another folder and gives the same bits as the case the variant ran: the metal blade at the
// paper's two metallic reference states (Tables 2 and 3: J = 0.5, beta75 = 15 and J = 0.8,
// beta75 = 25) and the composite [0/90/-22.5]s at J = 0.5, beta75 = 15 (Fig. 5's band).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "propopt/case_formats/case_file.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/studies/paper/reproduce.hpp"

namespace propopt {
namespace {

namespace fs = std::filesystem;

void expect_same_bits(const CoupledResult& a, const CoupledResult& b, const std::string& what) {
  EXPECT_EQ(a.CT, b.CT) << what;
  EXPECT_EQ(a.CP, b.CP) << what;
  EXPECT_EQ(a.tip_twist_deg, b.tip_twist_deg) << what;
  EXPECT_EQ(a.passes, b.passes) << what;
}

TEST(WrittenCase, EveryVariantsCaseJsonRerunsFromAnotherFolderWithTheSameNumbers) {
  const PaperTables paper = load_paper_tables(default_paper_tables_path());
  const OptimizationCase base = load_optimization_case(std::nullopt);
  ReproduceSettings s;
  const fs::path dir = fs::temp_directory_path() / ("propopt-written-case-" + std::to_string(::getpid()));
  for (const std::string& name : variant_catalogue_names()) {
    VariantResult v;
    v.name = name;
    v.definition = variant_named(name);
    const OptimizationCase ran = prepare_variant(v, base, paper, s, 2);
    const fs::path file = dir / name / "case.json";
    fs::create_directories(file.parent_path());
    std::ofstream(file) << v.case_json.dump(2) << "\n";
    const Case reread = load_case(file);
    const CoupledAnalysis a(ran.analysis_case), b(reread);
    for (const OperatingCondition op : {OperatingCondition{0.5, 15.0}, OperatingCondition{0.8, 25.0}})
      expect_same_bits(a.run_metal(op), b.run_metal(op), name + " metal at J = " + std::to_string(op.J));
    const std::vector<double> plies = ran.analysis_case.stack("[0/90/theta]s").ply_angles(std::vector<double>{-22.5});
    expect_same_bits(a.run(plies, {0.5, 15.0}), b.run(plies, {0.5, 15.0}), name + " composite");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace propopt
