// Issue 16: every registered backend through every class of bad input. Each case runs in a
// forked child with a hang timeout, so a loop fails the test instead of blocking ctest, and each
// asserts one exact outcome: the input guard throws std::invalid_argument naming the cloud (or
// the setting key), or the backend returns a finite rigid result. The loop is over
// backend_names(), so a new backend is covered without editing this file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "algorithms/registration/registry.hpp"
#include "datasets/patch/back_patch.hpp"
#include "tests/registration/settings_ranges.hpp"

namespace bathbench {
namespace {

// Most cases take well under a second; standard_cf's SAC-IA over every FPFH took 30 s on the
// shared machine at load 11. A case still running after this is a hang.
constexpr unsigned kHangTimeoutS = 120;

// What a case did, as the child reports it: the outcome, then a line of detail.
enum class Outcome { kThrewInvalidArgument, kFiniteRigidResult, kBadResult, kOtherException };

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kThrewInvalidArgument:
      return "threw std::invalid_argument";
    case Outcome::kFiniteRigidResult:
      return "returned a finite rigid result";
    case Outcome::kBadResult:
      return "returned a non-finite or non-rigid T";
    case Outcome::kOtherException:
      return "threw something else";
  }
  return "?";
}

struct Report {
  bool finished = false;  ///< false: the child hung (killed by SIGALRM) or crashed
  std::string how;        ///< the signal or exit code when it did not finish
  Outcome outcome = Outcome::kOtherException;
  std::string detail;  ///< the exception's message, or the result's status
};

bool finite_rigid(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  return T.matrix().allFinite() &&
         (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-4 &&
         std::abs(R.determinant() - 1.0) < 1e-4;
}

// Runs `body` in a child process; the child writes its outcome and detail into a pipe.
Report run_isolated(const std::function<RegistrationResult()>& body) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    alarm(kHangTimeoutS);
    Outcome outcome;
    std::string detail;
    try {
      const RegistrationResult result = body();
      outcome =
          finite_rigid(result.T_target_source) ? Outcome::kFiniteRigidResult : Outcome::kBadResult;
      detail = result.status;
    } catch (const std::invalid_argument& e) {
      outcome = Outcome::kThrewInvalidArgument;
      detail = e.what();
    } catch (const std::exception& e) {
      outcome = Outcome::kOtherException;
      detail = e.what();
    }
    const std::string message = std::to_string(static_cast<int>(outcome)) + "\n" + detail;
    if (write(fds[1], message.data(), message.size()) < 0) _exit(3);
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof(buffer))) > 0;) text.append(buffer, n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  Report report;
  if (WIFSIGNALED(status)) {
    report.how = WTERMSIG(status) == SIGALRM
                     ? "hung (no answer in " + std::to_string(kHangTimeoutS) + " s)"
                     : "killed by signal " + std::to_string(WTERMSIG(status));
    return report;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty()) {
    report.how = "exited with " + std::to_string(WEXITSTATUS(status));
    return report;
  }
  const auto newline = text.find('\n');
  report.finished = true;
  report.outcome = static_cast<Outcome>(std::stoi(text.substr(0, newline)));
  report.detail = text.substr(newline + 1);
  return report;
}

Cloud patch(std::uint64_t seed, double scale = 1.0, const Eigen::Vector3f& offset = {0, 0, 0},
            int points = BackPatchSettings{}.points) {
  BackPatchSettings settings;
  settings.points = points;
  Cloud cloud;
  for (const auto& p : sample_back_patch(settings, seed)) {
    cloud.points.push_back(p * static_cast<float>(scale) + offset);
  }
  return cloud;
}

// A fresh backend; `exec` runs nothing without a command, so it gets one that answers with the
// guess (any Python 3: the exchange and the guards are under test here, not a method).
std::unique_ptr<Backend> configured_backend(const std::string& name) {
  auto backend = make_backend(name);
  if (name == "exec") {
    backend->settings().set(
        "command",
        "python3 -c \"import json, sys; a = sys.argv; json.dump({'status': 'ok', "
        "'T_target_source': [float(x) for x in open(a[3]).read().split()]}, open(a[4], 'w'))\"");
  }
  return backend;
}

// A near guess of the kind the track protocol gives: a small turn and shift.
Eigen::Isometry3d near_motion() {
  return Eigen::Translation3d(0.004, -0.002, 0.003) *
         Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.3, 1.0, 0.2).normalized());
}

Cloud moved(Cloud cloud, const Eigen::Isometry3d& T) {
  for (auto& p : cloud.points) p = (T * p.cast<double>()).cast<float>();
  return cloud;
}

// Every k-th point only: one point per voxel, the case that filled fast_track's hash.
Cloud thinned(const Cloud& cloud, std::size_t k) {
  Cloud out;
  for (std::size_t i = 0; i < cloud.points.size(); i += k) out.points.push_back(cloud.points[i]);
  return out;
}

// The child hands back only text: T's 16 doubles in hex go into the status.
RegistrationResult with_bits(RegistrationResult result) {
  std::string bits;
  for (int i = 0; i < 16; ++i) {
    char text[40];
    std::snprintf(text, sizeof(text), "%a ", result.T_target_source.data()[i]);
    bits += text;
  }
  result.status = bits;
  return result;
}

struct BadCloud {
  std::string name;
  std::function<Cloud()> make;
  std::string message;  ///< a part of the guard's message
};

std::vector<BadCloud> bad_clouds() {
  return {
      {"empty", [] { return Cloud{}; }, "0 finite points"},
      {"single_point", [] { return Cloud{{Eigen::Vector3f(0.0f, 0.0f, 0.86f)}}; },
       "1 finite points"},
      {"nan_filled",
       [] {
         Cloud c;
         c.points.assign(1000, Eigen::Vector3f::Constant(std::nanf("")));
         return c;
       },
       "0 finite points"},
      {"one_point_5000_times",
       [] {
         Cloud c;
         c.points.assign(5000, Eigen::Vector3f(0.01f, -0.02f, 0.86f));
         return c;
       },
       "coincide"},
      {"collinear",
       [] {
         Cloud c;
         for (int i = 0; i < 2000; ++i) c.points.emplace_back(0.0002f * i, 0.0001f * i, 0.86f);
         return c;
       },
       "on a line"},
      {"millimetres", [] { return patch(5, 1000.0); }, "units?"},
      {"kilometres", [] { return patch(5, 0.001); }, "units?"},
      {"far_from_origin",
       [] {
         return patch(5, 1.0, {7000.0f, 0.0f, 0.0f});
       },
       "from the origin"},
  };
}

class BadInputs : public ::testing::TestWithParam<std::string> {};

// Each bad cloud as the source and as the target: the guard throws, naming which one.
TEST_P(BadInputs, DegenerateOrMisscaledCloudsThrowNamingTheCloud) {
  const Cloud good = patch(1);
  for (const auto& bad : bad_clouds()) {
    for (const bool as_source : {true, false}) {
      const std::string role = as_source ? "source" : "target";
      const Report r = run_isolated([&] {
        const Cloud cloud = bad.make();
        return configured_backend(GetParam())
            ->align(as_source ? cloud : good, as_source ? good : cloud,
                    Eigen::Isometry3d::Identity());
      });
      SCOPED_TRACE(bad.name + " as " + role);
      ASSERT_TRUE(r.finished) << r.how;
      EXPECT_EQ(r.outcome, Outcome::kThrewInvalidArgument)
          << outcome_name(r.outcome) << ": " << r.detail;
      EXPECT_NE(r.detail.find(role + " cloud"), std::string::npos) << r.detail;
      EXPECT_NE(r.detail.find(bad.message), std::string::npos) << r.detail;
    }
  }
}

TEST_P(BadInputs, ANonRigidGuessThrows) {
  const Report r = run_isolated([&] {
    Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
    guess.linear() *= 1.5;
    return configured_backend(GetParam())->align(patch(1), patch(2), guess);
  });
  ASSERT_TRUE(r.finished) << r.how;
  EXPECT_EQ(r.outcome, Outcome::kThrewInvalidArgument) << r.detail;
  EXPECT_NE(r.detail.find("initial guess"), std::string::npos) << r.detail;
}

// Non-finite points among good ones are dropped: the result is the one without them, bit for bit.
TEST_P(BadInputs, NonFinitePointsAreDroppedNotUsed) {
  // 5,000 points keep the coarse-to-fine backends at a few seconds.
  const Cloud source = patch(1, 1.0, {0, 0, 0}, 5000);
  const Cloud target = moved(patch(2, 1.0, {0, 0, 0}, 5000), near_motion());
  auto with_nans = [](const Cloud& c) {
    Cloud out;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      out.points.push_back(c.points[i]);
      if (i % 10 == 0) out.points.emplace_back(std::nanf(""), 0.0f, INFINITY);
    }
    return out;
  };
  const Report a = run_isolated([&] {
    return with_bits(configured_backend(GetParam())->align(source, target, near_motion()));
  });
  const Report b = run_isolated([&] {
    return with_bits(
        configured_backend(GetParam())->align(with_nans(source), with_nans(target), near_motion()));
  });
  ASSERT_TRUE(a.finished && b.finished) << a.how << " / " << b.how;
  ASSERT_EQ(a.outcome, Outcome::kFiniteRigidResult) << a.detail;
  ASSERT_EQ(b.outcome, Outcome::kFiniteRigidResult) << b.detail;
  EXPECT_EQ(a.detail, b.detail);
}

// Sparse clouds, as a quarter-resolution camera gives: every 8th and every 40th point of the
// patch (2,500 and 500 points, mostly one per voxel: the first overfilled fast_track's hash,
// which had room for half as many cells as points / 2). Each returns a finite rigid result,
// whatever its status.
TEST_P(BadInputs, SparseCloudsReturnAFiniteRigidResult) {
  for (const std::size_t k : {8u, 40u}) {
    const Report r = run_isolated([&] {
      return configured_backend(GetParam())
          ->align(thinned(patch(1), k), thinned(moved(patch(2), near_motion()), k), near_motion());
    });
    SCOPED_TRACE("every " + std::to_string(k) + "th point");
    ASSERT_TRUE(r.finished) << r.how;
    EXPECT_EQ(r.outcome, Outcome::kFiniteRigidResult)
        << outcome_name(r.outcome) << ": " << r.detail;
  }
}

// Every numeric setting rejects a value just outside its declared range, naming the key, the
// value and the range, and accepts both ends. `threads` of a backend cannot be 0 or -2.
TEST_P(BadInputs, SettingsOutsideTheirRangeThrowNamingTheKey) {
  auto backend = configured_backend(GetParam());
  test::expect_every_range_enforced(backend->settings());
  for (const char* threads : {"0", "-2", "100000"}) {
    if (std::any_of(backend->settings().all().begin(), backend->settings().all().end(),
                    [](const Setting& s) { return s.name == "threads"; })) {
      EXPECT_THROW(backend->settings().set("threads", threads), std::invalid_argument) << threads;
    }
  }
}

// The output guard, on a test double that returns what a faulty backend could.
class Faulty final : public Backend {
 public:
  explicit Faulty(std::function<void(RegistrationResult&)> fault) : fault_(std::move(fault)) {}
  std::string name() const override { return "faulty"; }
  std::string label() const override { return "faulty"; }
  std::string description() const override { return "test double"; }
  SettingsTable& settings() override { return table_; }

 protected:
  RegistrationResult align_impl(const Cloud&, const Cloud&, const Eigen::Isometry3d& T) override {
    RegistrationResult result;
    result.T_target_source = T;
    result.converged = true;
    result.status = "ok";
    fault_(result);
    return result;
  }

 private:
  std::function<void(RegistrationResult&)> fault_;
  SettingsTable table_;
};

TEST(OutputGuard, FlagsWhatWouldOtherwisePassForOk) {
  const Cloud source = patch(1);
  const Cloud target = moved(patch(2), near_motion());
  const Cloud far_target = moved(patch(2), Eigen::Isometry3d(Eigen::Translation3d(0.2, 0, 0)));
  const Eigen::Isometry3d moved_T = near_motion();
  struct Case {
    std::string name;
    std::function<void(RegistrationResult&)> fault;
    const Cloud* target;
    std::string status;  ///< a part of the flagged status
  };
  const std::vector<Case> cases = {
      {"nan_T", [](RegistrationResult& r) { r.T_target_source.matrix()(0, 3) = std::nan(""); },
       &target, "non-finite transform"},
      {"scaled_T", [](RegistrationResult& r) { r.T_target_source.linear() *= 1.1; }, &target,
       "non-rigid transform"},
      {"nan_fitness", [](RegistrationResult& r) { r.fitness_m = std::nan(""); }, &target,
       "non-finite fitness"},
      {"not_converged_ok", [](RegistrationResult& r) { r.converged = false; }, &target,
       "not converged"},
      {"unchanged_guess", [](RegistrationResult&) {}, &far_target, "unchanged"},
  };
  for (const auto& c : cases) {
    Faulty backend(c.fault);
    const auto result = backend.align(source, *c.target, moved_T);
    EXPECT_FALSE(result.converged) << c.name;
    EXPECT_NE(result.status, "ok") << c.name;
    EXPECT_NE(result.status.find(c.status), std::string::npos) << c.name << ": " << result.status;
    EXPECT_TRUE(finite_rigid(result.T_target_source)) << c.name;
  }
  // The guess unchanged where it already fits (source and target centroids together) is "ok",
  // and a fault-free result passes untouched.
  Faulty fine([](RegistrationResult&) {});
  const auto ok = fine.align(source, target, moved_T);
  EXPECT_EQ(ok.status, "ok");
  EXPECT_TRUE(ok.converged);
  EXPECT_TRUE(ok.T_target_source.isApprox(moved_T));
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, BadInputs, ::testing::ValuesIn(backend_names()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return param.param;
                         });

}  // namespace
}  // namespace bathbench
