// Courses: the shipped one reads; a course's mistakes are errors with file, line, column and
// field; an exercise is locked until what it requires is passed, closed when its attempts are
// spent without a pass; the standard asks for a success and the scores it names.
#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <string>

#include "rcvsim/records/course.h"
#include "records_support.h"

namespace rcvsim {
namespace {

const std::string kSource = RCVSIM_SOURCE_DIR;

// a course over the shipped scenarios, as if in courses/
Result<Course> course(const std::string& text) {
  return parseCourse(text, "test.toml", kSource + "/courses");
}

const char* const kTwoStep = R"(name = "Two steps"
[[modules]]
name = "First"
[[modules.exercises]]
id = "yard"
scenario = "../scenarios/training_yard.toml"
pass = { score = 80, skills = { safety = 90 } }
[[modules.exercises]]
id = "breach"
scenario = "../scenarios/breach.toml"
attempts = 2
)";

AttemptRecord attemptAt(const std::string& exercise, const std::string& result, double score,
                        double safety = 100) {
  AttemptRecord a = test::sampleAttempt("Ana", 1);
  a.course = "test";
  a.exercise = exercise;
  a.result = result;
  a.score = score;
  a.skills = {{"safety", safety}};
  return a;
}

ExerciseState stateOf(const Course& c, const std::vector<AttemptRecord>& attempts,
                      const std::string& id) {
  for (const ExerciseProgress& p : courseProgress(c, attempts))
    if (p.exercise->id == id) return p.state;
  return ExerciseState::Locked;
}

TEST(Course, TheShippedCourseReadsWithEveryScenarioAndFamiliarisationFirst) {
  Result<Course> c = loadCourse(kSource + "/courses/mv3_operator.toml");
  ASSERT_TRUE(c.ok()) << c.describeErrors();
  EXPECT_EQ(c->id, "mv3_operator");
  ASSERT_EQ(c->modules.size(), 3u);
  EXPECT_EQ(c->modules[0].name, "Familiarisation");
  EXPECT_EQ(c->modules[1].name, "Proving ground");
  EXPECT_EQ(c->modules[2].name, "Tasks");
  const std::vector<const Exercise*> all = c->exercises();
  ASSERT_GE(all.size(), 8u);
  EXPECT_TRUE(all.front()->prerequisites.empty());
  // a new trainee may take the yard only
  const std::vector<ExerciseProgress> fresh = courseProgress(c.value(), {});
  EXPECT_EQ(fresh[0].state, ExerciseState::Open);
  for (size_t i = 1; i < fresh.size(); ++i) EXPECT_EQ(fresh[i].state, ExerciseState::Locked);
  EXPECT_EQ(nextExercise(c.value(), {}), all.front());
}

TEST(Course, AnExerciseIsLockedUntilItsPrerequisiteIsPassedAndClosedWhenItsAttemptsAreSpent) {
  Result<Course> c = course(kTwoStep);
  ASSERT_TRUE(c.ok()) << c.describeErrors();
  std::vector<AttemptRecord> attempts;
  EXPECT_EQ(stateOf(c.value(), attempts, "breach"), ExerciseState::Locked);
  attempts.push_back(attemptAt("yard", "success", 79));  // below the score
  EXPECT_EQ(stateOf(c.value(), attempts, "yard"), ExerciseState::Open);
  EXPECT_EQ(stateOf(c.value(), attempts, "breach"), ExerciseState::Locked);
  attempts.push_back(attemptAt("yard", "success", 95, 85));  // below the safety it asks
  EXPECT_EQ(stateOf(c.value(), attempts, "breach"), ExerciseState::Locked);
  attempts.push_back(attemptAt("yard", "failure", 99));  // not a success
  EXPECT_EQ(stateOf(c.value(), attempts, "breach"), ExerciseState::Locked);
  attempts.push_back(attemptAt("yard", "success", 85, 95));
  EXPECT_EQ(stateOf(c.value(), attempts, "yard"), ExerciseState::Passed);
  EXPECT_EQ(stateOf(c.value(), attempts, "breach"), ExerciseState::Open);
  EXPECT_EQ(nextExercise(c.value(), attempts)->id, "breach");
  const std::vector<ExerciseProgress> p = courseProgress(c.value(), attempts);
  EXPECT_EQ(p[0].attempts, 4);
  EXPECT_DOUBLE_EQ(*p[0].best_score, 99);
  attempts.push_back(attemptAt("breach", "failure", 10));
  attempts.push_back(attemptAt("breach", "time-out", 20));
  EXPECT_EQ(stateOf(c.value(), attempts, "breach"), ExerciseState::Closed);
  EXPECT_EQ(nextExercise(c.value(), attempts), nullptr);
  // another course's attempts at an exercise of the same id count for nothing here
  AttemptRecord elsewhere = attemptAt("yard", "success", 100);
  elsewhere.course = "another";
  EXPECT_EQ(stateOf(c.value(), {elsewhere}, "breach"), ExerciseState::Locked);
}

struct BadCourse {
  const char* text;
  const char* expected;  // file:line:column: field: message, as printed
  // a test's name shows the case by its field, not by its bytes
  friend void PrintTo(const BadCourse& c, std::ostream* os) {
    std::string field = c.expected;
    field = field.substr(0, field.find(": ", field.find("test.toml:") == 0 ? 10 : 0));
    for (char& ch : field)
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    *os << field;
  }
};

class BadCourses : public testing::TestWithParam<BadCourse> {};

TEST_P(BadCourses, AreRefusedWithFileLineColumnAndField) {
  Result<Course> c = course(GetParam().text);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.describeErrors().find(GetParam().expected), std::string::npos) << c.describeErrors();
}

INSTANTIATE_TEST_SUITE_P(
    Course, BadCourses,
    testing::Values(
        BadCourse{"name = \"c\"\n[[modules]]\nname = \"m\"\n[[modules.exercises]]\nid = \"a\"\n"
                  "scenario = \"../scenarios/training_yard.toml\"\nrequires = [\"b\"]\n",
                  "test.toml:7:13: modules[0].exercises[0].requires[0]: \"b\" is no exercise "
                  "before this one"},
        BadCourse{"name = \"c\"\n[[modules]]\nname = \"m\"\n[[modules.exercises]]\nid = \"a\"\n"
                  "scenario = \"nowhere.toml\"\n",
                  "test.toml:6:12: modules[0].exercises[0].scenario: no scenario file at"},
        BadCourse{"name = \"c\"\n[[modules]]\nname = \"m\"\n[[modules.exercises]]\nid = \"a\"\n"
                  "scenario = \"../scenarios/breach.toml\"\n[[modules.exercises]]\nid = \"a\"\n"
                  "scenario = \"../scenarios/breach.toml\"\n",
                  "test.toml:8:6: modules[0].exercises[1].id: two exercises have the id \"a\""},
        BadCourse{"name = \"c\"\n[[modules]]\nname = \"m\"\n[[modules.exercises]]\nid = \"a\"\n"
                  "scenario = \"../scenarios/breach.toml\"\npass = { score = 101 }\n",
                  "test.toml:7:18: modules[0].exercises[0].pass.score: value 101 is out of range"},
        BadCourse{"name = \"c\"\n[[modules]]\nname = \"m\"\n[[modules.exercises]]\nid = \"a\"\n"
                  "scenario = \"../scenarios/breach.toml\"\npass = { skills = { safty = 1 } }\n",
                  "modules[0].exercises[0].pass.skills.safty: unknown key (did you mean "
                  "`safety`?)"},
        BadCourse{"name = \"c\"\n[[modules]]\nname = \"m\"\n[[modules.exercises]]\n"
                  "scenario = \"../scenarios/breach.toml\"\n",
                  "modules[0].exercises[0].id: "},
        BadCourse{"[[modules]]\nname = \"m\"\n", "test.toml:1:1: name: "},
        BadCourse{"name = \"c\"\n[[modules]]\nname = \"m\"\n[[modules.exercises]]\nid = \"a\"\n"
                  "scenario = \"../scenarios/breach.toml\"\nattempts = -1\n",
                  "modules[0].exercises[0].attempts: value -1 is out of range"},
        BadCourse{"name = \"c\"\nmodules = 3\n", "test.toml:2:11: modules: expected an array"}));

}  // namespace
}  // namespace rcvsim
