// A run's stamp (studies/run_stamp.hpp): what the studies that resume a folder of runs compare to
// tell a run of today's simulator and inputs from a stale one.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "studies/run_stamp.hpp"

namespace fs = std::filesystem;
using studies::expected_run_stamp;

namespace {
const std::string kCut = "scenarios/tests/reduced/cutting.toml";

void write_summary(const fs::path& dir, const std::string& rows) {
  fs::create_directories(dir);
  std::ofstream(dir / "summary.csv") << "quantity,simulated,physical,unit,error_pct\nstatus,complete,,-,\n" << rows;
}
}  // namespace

TEST_CASE("a run's stamp follows its resolved document and the contents of the files it reads", "[stamp]") {
  const studies::RunStamp a = expected_run_stamp(kCut, "", {});
  CHECK(a.simulator.size() == 16);
  CHECK(a.inputs.size() == 16);
  CHECK(expected_run_stamp(kCut, "", {}).inputs == a.inputs);
  // a key set to the value it had: the same document; another value, or a parameter file laid over: another
  CHECK(expected_run_stamp(kCut, "", {"cutter.mesh_unit=\"mm\""}).inputs == a.inputs);
  CHECK(expected_run_stamp(kCut, "", {"bond.scatter_seed=7"}).inputs != a.inputs);
  CHECK(expected_run_stamp(kCut, "scenarios/parameters/joint_wood_tough.toml", {}).inputs != a.inputs);
  // the cutter mesh by its contents: a copy at a path of its own, then edited in place
  const fs::path mesh = fs::temp_directory_path() / "stemcut_stamp_cutter.obj";
  fs::copy_file("meshes/cutter_d400_t3_bevel25.obj", mesh, fs::copy_options::overwrite_existing);
  const std::vector<std::string> set = {"cutter.mesh=\"" + mesh.string() + "\""};
  const studies::RunStamp b1 = expected_run_stamp(kCut, "", set);
  CHECK(expected_run_stamp(kCut, "", set).inputs == b1.inputs);
  std::ofstream(mesh, std::ios::app) << "# an edit that changes the file, not the solid\n";
  CHECK(expected_run_stamp(kCut, "", set).inputs != b1.inputs);
  fs::remove(mesh);
}

TEST_CASE("a run is current only when finished, by this simulator, of these inputs, and a stale one is cleared", "[stamp]") {
  const fs::path d = fs::temp_directory_path() / "stemcut_stamp_run";
  fs::remove_all(d);
  const studies::RunStamp now{studies::simulator_stamp(), "0123456789abcdef"};
  std::string why;
  CHECK_FALSE(studies::run_is_current(d.string(), now, &why));
  CHECK(why == "not finished");
  write_summary(d, "peak_force,1,,N,\n");
  CHECK_FALSE(studies::run_is_current(d.string(), now, &why));
  CHECK(why.find("no stamp") != std::string::npos);
  write_summary(d, "simulator,ffffffffffffffff,,-,\ninputs,0123456789abcdef,,-,\n");
  CHECK_FALSE(studies::run_is_current(d.string(), now, &why));
  CHECK(why == "the simulator changed since its run");
  write_summary(d, "simulator," + now.simulator + ",,-,\ninputs,0123456789abcdee,,-,\n");
  CHECK_FALSE(studies::run_is_current(d.string(), now, &why));
  CHECK(why.find("its inputs") == 0);
  write_summary(d, "simulator," + now.simulator + ",,-,\ninputs,0123456789abcdef,,-,\n");
  CHECK(studies::run_is_current(d.string(), now, &why));
  CHECK(studies::resume_run("r", d.string(), now, {"case.txt"}));
  CHECK(fs::exists(d / "summary.csv"));
  // stale: not taken, and its summary gone, so that a failed redo cannot pass for done; the old
  // run kept aside under its stamp, the study's input for the new run (here case.txt) left in place
  std::ofstream(d / "run.h5") << "an old run";
  std::ofstream(d / "case.txt") << "the case";
  CHECK_FALSE(studies::resume_run("r", d.string(), {now.simulator, "fedcba9876543210"}, {"case.txt"}));
  CHECK_FALSE(fs::exists(d / "summary.csv"));
  CHECK_FALSE(fs::exists(d / "run.h5"));
  CHECK(fs::exists(d / "case.txt"));
  const fs::path aside = d / ("superseded_" + now.simulator + "_0123456789abcdef");
  CHECK(fs::exists(aside / "summary.csv"));
  CHECK(fs::exists(aside / "run.h5"));
  // a second stale run of the same stamp goes beside the first, not over it
  write_summary(d, "simulator," + now.simulator + ",,-,\ninputs,0123456789abcdef,,-,\n");
  CHECK_FALSE(studies::resume_run("r", d.string(), {now.simulator, "fedcba9876543210"}, {"case.txt"}));
  CHECK(fs::exists(d / ("superseded_" + now.simulator + "_0123456789abcdef_2") / "summary.csv"));
  fs::remove_all(d);
}

TEST_CASE("a validation's stamp follows its parameters, its lab scenarios and its tests", "[stamp]") {
  const std::string lab = "scenarios/tests/reduced", ref = "scenarios/reference/table7_physical_tests.csv";
  const studies::RunStamp all = studies::expected_validation_stamp("", lab, ref, {});
  CHECK(studies::expected_validation_stamp("", lab, ref, {}).inputs == all.inputs);
  CHECK(studies::expected_validation_stamp("", lab, ref, {"bending"}).inputs != all.inputs);
  CHECK(studies::expected_validation_stamp("scenarios/parameters/joint_wood.toml", lab, ref, {}).inputs != all.inputs);
  CHECK(studies::validation_scenario_files(lab, {"tension", "bending"}) ==
        std::vector<std::string>{lab + "/bending.toml", lab + "/tension.toml"});
  const fs::path d = fs::temp_directory_path() / "stemcut_stamp_validation";
  fs::remove_all(d);
  fs::create_directories(d);
  std::string why;
  CHECK_FALSE(studies::validation_stamp_current(d.string(), all, &why));
  studies::write_validation_stamp(d.string(), all);
  CHECK(studies::validation_stamp_current(d.string(), all, &why));
  CHECK_FALSE(studies::validation_stamp_current(d.string(), {all.simulator, "0000000000000000"}, &why));
  CHECK(why.find("its inputs") == 0);
  fs::remove_all(d);
}
