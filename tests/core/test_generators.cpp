// The exercise generators: reproducible, never degenerate, nice when easy, no
// repeats within a sheet, and the --sections names.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/core/math/trig.hpp"

namespace qtutor {
namespace {

std::vector<std::string> all_slugs() {
    std::vector<std::string> slugs;
    for (const auto& section : generator_spec().sections) slugs.push_back(section.slug);
    return slugs;
}

std::vector<std::string> keys_of(const std::vector<Exercise>& exercises) {
    std::vector<std::string> keys;
    for (const auto& e : exercises) keys.push_back(e.id + "|" + std::to_string(e.prompt) + "|" + canonical_key(e.problem));
    return keys;
}

bool all_exact(const Quaternion& q) {
    const auto c = q.components();
    return std::all_of(c.begin(), c.end(), [](const Number& n) { return n.is_exact(); });
}

bool all_exact(const Vec3& v) { return v.x.is_exact() && v.y.is_exact() && v.z.is_exact(); }

bool is_rational(const Number& n) { return n.is_exact() && n.exact().is_rational(); }

bool is_small_integer(const Number& n, std::int64_t max) {
    return is_rational(n) && n.exact().rational().is_integer() && n.exact().rational().abs() <= Rational(max);
}

// The operand forms a kind is drawn in.
std::vector<OperandForm> forms_of(Kind kind) {
    if (kind == Kind::Rotate) return {OperandForm::Standard, OperandForm::AxisAngle};
    return {OperandForm::Standard};
}

// Checks one drawn problem for degeneracy with the core's own functions; returns
// what is wrong, or an empty string.
std::string degeneracy(const Problem& p) {
    for (const auto& q : p.quaternions) {
        if (norm_squared(q).is_zero()) return "N(q) = 0";
        if (!all_exact(q)) return "inexact quaternion";
    }
    if (p.axis && p.axis->is_zero()) return "zero axis";
    if (p.axis && !all_exact(*p.axis)) return "inexact axis";
    if (p.vector && !all_exact(*p.vector)) return "inexact vector";
    if (p.angle) {
        if (!p.angle->degrees.is_exact()) return "inexact angle";
        const double d = p.angle->degrees.to_double();
        if (d <= 0 || d >= 360) return "angle outside (0, 360)";
    }
    const auto needs = [&](std::size_t quaternions, std::size_t scalars, bool axis, bool angle, bool vector) {
        return p.quaternions.size() == quaternions && p.scalars.size() == scalars && p.axis.has_value() == axis &&
               p.angle.has_value() == angle && p.vector.has_value() == vector;
    };
    switch (p.kind) {
        case Kind::Parts:
        case Kind::Norm:
        case Kind::Length:
        case Kind::Normalize:
        case Kind::Conjugate:
        case Kind::Inverse:
            if (!needs(1, 0, false, false, false)) return "wrong operands";
            break;
        case Kind::Matrix:
            if (!needs(1, 0, false, false, false)) return "wrong operands";
            if (norm_squared(p.quaternions[0]) != Number(1)) return "matrix of a quaternion that is not unit";
            break;
        case Kind::Dot:
        case Kind::Add:
        case Kind::Product:
            if (!needs(2, 0, false, false, false)) return "wrong operands";
            break;
        case Kind::Angle: {
            if (!needs(2, 0, false, false, false)) return "wrong operands";
            const auto& q1 = p.quaternions[0];
            const auto& q2 = p.quaternions[1];
            if (q1 == q2 || q1 == -q2) return "angle between equal or opposite quaternions";
            const Number c = dot(normalized(q1), normalized(q2));
            if (c.to_double() < -1.0 || c.to_double() > 1.0) return "normalized dot outside [-1, 1]";
            if (c == Number(1) || c == Number(-1)) return "angle between parallel quaternions";
            break;
        }
        case Kind::Combine:
            if (!needs(2, 2, false, false, false)) return "wrong operands";
            if (p.scalars[0].is_zero() || p.scalars[1].is_zero()) return "zero scalar";
            if (p.scalars[0] == Number(1) && p.scalars[1] == Number(1)) return "a = b = 1";
            break;
        case Kind::FromParts:
            if (!needs(0, 1, false, false, true)) return "wrong operands";
            break;
        case Kind::Vector:
            if (!needs(0, 0, false, false, true)) return "wrong operands";
            if (p.vector->is_zero()) return "zero vector";
            break;
        case Kind::Rotation:
        case Kind::Exp:
        case Kind::Rodrigues:
            if (!needs(0, 0, true, true, false)) return "wrong operands";
            break;
        case Kind::Units:
            if (!needs(0, 0, false, false, false) || p.units.empty()) return "wrong operands";
            break;
        case Kind::Compose:
            if (!needs(0, 0, true, true, false) || !p.axis2 || !p.angle2) return "wrong operands";
            if (cross(*p.axis, *p.axis2).is_zero()) return "parallel axes";
            break;
        case Kind::AxisAngle:
            if (!needs(1, 0, false, false, false)) return "wrong operands";
            if (norm_squared(p.quaternions[0]).is_zero()) return "the zero quaternion";
            if (p.quaternions[0].vector().is_zero()) return "no turn";
            break;
        case Kind::FromMatrix:
            if (!needs(0, 0, false, false, false) || !p.matrix) return "wrong operands";
            if (!is_rotation_matrix(*p.matrix)) return "not a rotation";
            if (*p.matrix == Matrix3::identity()) return "the identity";
            break;
        case Kind::Rotate:
            if (!needs(1, 0, false, false, true) && !needs(0, 0, true, true, true)) return "wrong operands";
            if (!p.quaternions.empty() && norm_squared(p.quaternions[0]) != Number(1)) return "rotate by a non-unit q";
            break;
    }
    return {};
}

TEST(Generators, SameSeedGivesIdenticalExercises) {
    for (const Difficulty d : all_difficulties) {
        const auto a = generate_exercises(all_slugs(), 4, d, generator_spec(), 2026);
        const auto b = generate_exercises(all_slugs(), 4, d, generator_spec(), 2026);
        ASSERT_EQ(a.size(), 19u * 4u); // the chapter's fourteen sections and issue 16's five
        EXPECT_EQ(keys_of(a), keys_of(b)) << difficulty_name(d);
    }
}

TEST(Generators, EveryGeneratedProblemIsSolved) {
    // What a sheet's answer key will do: solve each exercise with the solver of `qtutor solve`.
    for (const Difficulty d : all_difficulties) {
        for (std::uint64_t seed = 0; seed < 5; ++seed) {
            for (const auto& e : generate_exercises(all_slugs(), 6, d, generator_spec(), seed)) {
                EXPECT_NO_THROW((void)solve(e.problem)) << difficulty_name(d) << " " << canonical_key(e.problem);
            }
        }
    }
}

TEST(Generators, KnownAnswerSheet) {
    // Frozen output: a change here changes every sheet already handed out. The
    // values were reproduced by an independent Python re-implementation of the
    // draw sequence (SplitMix64(derive_seed(1, slug)); prompt, then components
    // uniform in [−3, 3] with two nonzero; N a perfect square for length; a, b
    // from [1, 6] mapped to ±1..±3).
    const auto exercises = generate_exercises({"norm", "sums"}, 2, Difficulty::Easy, generator_spec(), 1);
    ASSERT_EQ(exercises.size(), 4u);
    EXPECT_EQ(keys_of(exercises), (std::vector<std::string>{
                                      "norm-1|0|norm q[2,-1,2,1,] s",
                                      "norm-2|2|length q[0,1,-2,-2,] s",
                                      "sums-1|1|add q[-3,-3,3,1,][2,2,1,1,] s",
                                      "sums-2|0|combine q[2,2,3,1,][-1,3,0,3,] s2,1,",
                                  }));
}

TEST(Generators, DifferentSeedsOrStudentsGiveDifferentExercises) {
    const auto base = keys_of(generate_exercises(all_slugs(), 3, Difficulty::Medium, generator_spec(), 7));
    EXPECT_NE(base, keys_of(generate_exercises(all_slugs(), 3, Difficulty::Medium, generator_spec(), 8)));
    const auto alice = keys_of(generate_exercises(all_slugs(), 3, Difficulty::Medium, generator_spec(), derive_seed(7, "alice")));
    const auto bob = keys_of(generate_exercises(all_slugs(), 3, Difficulty::Medium, generator_spec(), derive_seed(7, "bob")));
    EXPECT_NE(alice, bob);
    EXPECT_NE(alice, base);
    // Ids stay the same across students: only the problems change.
    const auto a = generate_exercises(all_slugs(), 3, Difficulty::Medium, generator_spec(), derive_seed(7, "alice"));
    const auto b = generate_exercises(all_slugs(), 3, Difficulty::Medium, generator_spec(), derive_seed(7, "bob"));
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].id, b[i].id);
        EXPECT_EQ(a[i].problem.kind, b[i].problem.kind);
    }
}

TEST(Generators, EveryKindAppearsAndSectionsCycleThroughTheirKinds) {
    const auto exercises = generate_exercises(all_slugs(), 4, Difficulty::Easy, generator_spec(), 11);
    std::set<Kind> kinds;
    std::set<int> prompts;
    for (const auto& e : exercises) kinds.insert(e.problem.kind);
    EXPECT_EQ(kinds.size(), all_kinds().size());

    std::size_t i = 0;
    for (const auto& section : generator_spec().sections) {
        for (int n = 0; n < 4; ++n, ++i) {
            const Exercise& e = exercises[i];
            EXPECT_EQ(e.section, section.slug);
            EXPECT_EQ(e.id, section.slug + "-" + std::to_string(n + 1));
            const KindSpec& expected = section.kinds[static_cast<std::size_t>(n) % section.kinds.size()];
            EXPECT_EQ(e.problem.kind, expected.kind) << e.id;
            ASSERT_GE(e.prompt, 0);
            ASSERT_LT(e.prompt, expected.prompt_count());
            prompts.insert(e.prompt);
        }
    }
    // Wordings are drawn, not always the first; rotate has six.
    EXPECT_TRUE(prompts.contains(0) && prompts.contains(1) && prompts.contains(2));
    EXPECT_LT(*prompts.rbegin(), 6);
}

TEST(Generators, RotateFollowsTheFormOfItsPrompt) {
    const auto exercises = generate_exercises({"rotate"}, 40, Difficulty::Medium, generator_spec(), 3);
    int by_quaternion = 0;
    int by_axis = 0;
    for (const auto& e : exercises) {
        const OperandForm form = generator_spec().find_section("rotate")->kinds[0].prompt_forms[static_cast<std::size_t>(e.prompt)];
        if (form == OperandForm::AxisAngle) {
            EXPECT_TRUE(e.problem.axis && e.problem.angle && e.problem.quaternions.empty()) << e.id;
            ++by_axis;
        } else {
            EXPECT_TRUE(!e.problem.axis && e.problem.quaternions.size() == 1) << e.id;
            ++by_quaternion;
        }
    }
    EXPECT_GT(by_quaternion, 5);
    EXPECT_GT(by_axis, 5);
}

TEST(Generators, TwoThousandDrawsPerKindAndDifficultyAreNeverDegenerate) {
    for (const Difficulty d : all_difficulties) {
        for (const KindInfo& info : all_kinds()) {
            for (const OperandForm form : forms_of(info.kind)) {
                SplitMix64 rng(derive_seed(1000 + static_cast<int>(d), info.name));
                for (int n = 0; n < 2000; ++n) {
                    const Problem p = draw_problem(info.kind, d, generator_spec(), rng, form);
                    ASSERT_EQ(p.kind, info.kind);
                    const std::string problem = degeneracy(p);
                    ASSERT_EQ(problem, "") << info.name << " " << difficulty_name(d) << ": " << canonical_key(p);
                    if (info.kind == Kind::Rotate) {
                        const Vec3 axis = p.axis ? *p.axis : p.quaternions[0].vector();
                        ASSERT_FALSE(cross(axis, *p.vector).is_zero()) << "vector along the axis: " << canonical_key(p);
                    }
                    if (info.kind == Kind::Product) {
                        ASSERT_FALSE(cross(p.quaternions[0].vector(), p.quaternions[1].vector()).is_zero());
                    }
                }
            }
        }
    }
}

TEST(Generators, EasyDrawsAreExactAndNice) {
    const std::set<double> special{60, 90, 120, 180};
    for (const KindInfo& info : all_kinds()) {
        for (const OperandForm form : forms_of(info.kind)) {
            SplitMix64 rng(derive_seed(77, info.name));
            for (int n = 0; n < 300; ++n) {
                const Problem p = draw_problem(info.kind, Difficulty::Easy, generator_spec(), rng, form);
                const bool unit_input = info.kind == Kind::Angle || info.kind == Kind::Matrix || info.kind == Kind::Rotate ||
                                        info.kind == Kind::AxisAngle;
                if (!unit_input) {
                    for (const auto& q : p.quaternions) {
                        for (const auto& c : q.components()) ASSERT_TRUE(is_small_integer(c, 3)) << canonical_key(p);
                    }
                }
                if (p.vector) {
                    for (const auto& c : p.vector->components()) ASSERT_TRUE(is_small_integer(c, 3)) << canonical_key(p);
                }
                for (const auto& s : p.scalars) ASSERT_TRUE(is_small_integer(s, 3)) << canonical_key(p);
                if (info.kind == Kind::Length || info.kind == Kind::Normalize || info.kind == Kind::Inverse) {
                    ASSERT_TRUE(is_rational(length(p.quaternions[0]))) << canonical_key(p);
                }
                if (p.angle) {
                    ASSERT_TRUE(special.contains(p.angle->degrees.to_double())) << canonical_key(p);
                    ASSERT_TRUE(is_rational(length(*p.axis))) << "axis of irrational length: " << canonical_key(p);
                    ASSERT_TRUE(all_exact(rotation_quaternion(*p.axis, *p.angle))) << canonical_key(p);
                }
                if (info.kind == Kind::Angle) {
                    const Number c = dot(p.quaternions[0], p.quaternions[1]);
                    ASSERT_TRUE(c.is_exact() && exact_acos(c.exact()).has_value()) << "not a special angle: " << canonical_key(p);
                }
                if (info.kind == Kind::AxisAngle) {
                    // A unit rotation quaternion with w ≥ 0 by one of the special angles.
                    ASSERT_EQ(norm_squared(p.quaternions[0]), Number(1)) << canonical_key(p);
                    ASSERT_GE(p.quaternions[0].w.sign(), 0) << canonical_key(p);
                    ASSERT_TRUE(special.contains(solve(p).answer.values[3].to_double())) << canonical_key(p);
                }
                if (info.kind == Kind::Matrix) {
                    for (const auto& row : rotation_matrix(p.quaternions[0]).rows) {
                        for (const auto& entry : row) ASSERT_TRUE(entry.is_exact()) << canonical_key(p);
                    }
                }
            }
        }
    }
}

TEST(Generators, MediumRotationsAreExactAndHardOnesGeneral) {
    for (const Kind kind : {Kind::Rotation, Kind::Exp, Kind::Rodrigues, Kind::Matrix}) {
        SplitMix64 medium(derive_seed(5, kind_info(kind).name));
        SplitMix64 hard(derive_seed(6, kind_info(kind).name));
        for (int n = 0; n < 300; ++n) {
            const Problem m = draw_problem(kind, Difficulty::Medium, generator_spec(), medium);
            const Problem h = draw_problem(kind, Difficulty::Hard, generator_spec(), hard);
            if (kind == Kind::Matrix) {
                for (const auto& row : rotation_matrix(m.quaternions[0]).rows) {
                    for (const auto& entry : row) ASSERT_TRUE(entry.is_exact()) << canonical_key(m);
                }
                continue;
            }
            // Rotation and exp use θ/2, Rodrigues θ itself.
            const Angle used_m = kind == Kind::Rodrigues ? *m.angle : m.angle->half();
            const Angle used_h = kind == Kind::Rodrigues ? *h.angle : h.angle->half();
            ASSERT_TRUE(cos_of(used_m).is_exact()) << canonical_key(m);
            ASSERT_FALSE(cos_of(used_h).is_exact()) << canonical_key(h);
        }
    }
}

TEST(Generators, HardDrawsUseFractionsRootsAndNonUnitAngleInputs) {
    SplitMix64 rng(31);
    bool fraction = false;
    bool root = false;
    bool non_unit = false;
    for (int n = 0; n < 500; ++n) {
        const Problem p = draw_problem(Kind::Product, Difficulty::Hard, generator_spec(), rng);
        for (const auto& q : p.quaternions) {
            for (const auto& c : q.components()) {
                fraction = fraction || (is_rational(c) && !c.exact().rational().is_integer());
                root = root || !is_rational(c);
            }
        }
        const Problem a = draw_problem(Kind::Angle, Difficulty::Hard, generator_spec(), rng);
        non_unit = non_unit || norm_squared(a.quaternions[0]) != Number(1);
    }
    EXPECT_TRUE(fraction);
    EXPECT_TRUE(root);
    EXPECT_TRUE(non_unit);
}

TEST(Generators, NoProblemRepeatsWithinASheet) {
    for (const Difficulty d : all_difficulties) {
        const auto exercises = generate_exercises(all_slugs(), 30, d, generator_spec(), 99);
        std::set<std::string> keys;
        for (const auto& e : exercises) keys.insert(canonical_key(e.problem));
        EXPECT_EQ(keys.size(), exercises.size()) << difficulty_name(d);
    }
    // The same check without canonical_key: no two exercises have equal operands.
    const auto norms = generate_exercises({"norm"}, 60, Difficulty::Easy, generator_spec(), 5);
    for (std::size_t i = 0; i < norms.size(); ++i) {
        for (std::size_t j = i + 1; j < norms.size(); ++j) {
            const bool same = norms[i].problem.kind == norms[j].problem.kind &&
                              norms[i].problem.quaternions == norms[j].problem.quaternions;
            ASSERT_FALSE(same) << norms[i].id << " and " << norms[j].id;
        }
    }
}

TEST(Generators, SectionsDrawIndependentlyAndCountsExtendASheet) {
    const auto alone = keys_of(generate_exercises({"product"}, 3, Difficulty::Medium, generator_spec(), 12));
    const auto with_others = keys_of(generate_exercises({"norm", "product", "angle"}, 3, Difficulty::Medium, generator_spec(), 12));
    ASSERT_EQ(with_others.size(), 9u);
    EXPECT_EQ(alone, std::vector<std::string>(with_others.begin() + 3, with_others.begin() + 6));
    const auto longer = keys_of(generate_exercises({"product"}, 5, Difficulty::Medium, generator_spec(), 12));
    ASSERT_EQ(longer.size(), 5u);
    EXPECT_EQ(alone, std::vector<std::string>(longer.begin(), longer.begin() + 3));
}

TEST(Generators, ATooSmallRangeGivesAClearError) {
    GeneratorSpec tiny = generator_spec();
    DifficultyRange& easy = tiny.difficulties[static_cast<std::size_t>(Difficulty::Easy)];
    easy.axes = {.list = {{0, 0, 1}}, .permute = false};
    easy.angles = {.degrees = {90}};
    EXPECT_EQ(generate_exercises({"rotation"}, 1, Difficulty::Easy, tiny, 1).size(), 1u);
    try {
        generate_exercises({"rotation"}, 2, Difficulty::Easy, tiny, 1);
        FAIL() << "two different rotations cannot be drawn from one axis and one angle";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("section 'rotation' has too few different easy rotation exercises for 2"), std::string::npos)
            << message;
    }
}

TEST(Generators, BadRequestsAreErrors) {
    EXPECT_THROW(generate_exercises({"norm"}, 0, Difficulty::Easy, generator_spec(), 1), Error);
    EXPECT_THROW(generate_exercises({"norm", "norm"}, 1, Difficulty::Easy, generator_spec(), 1), Error);
    try {
        generate_exercises({"norm", "quaternions"}, 1, Difficulty::Easy, generator_spec(), 1);
        FAIL() << "unknown section accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("unknown section 'quaternions'"), std::string::npos) << e.what();
    }
    SplitMix64 rng(1);
    EXPECT_THROW(draw_problem(Kind::Norm, Difficulty::Easy, generator_spec(), rng, OperandForm::AxisAngle), std::invalid_argument);
}

TEST(Generators, RestrictedSectionsDrawOnlyTheirKinds) {
    const auto exercises = generate_exercises({"norm:length", "sums:combine"}, 3, Difficulty::Easy, generator_spec(), 4);
    ASSERT_EQ(exercises.size(), 6u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(exercises[static_cast<std::size_t>(i)].problem.kind, Kind::Length);
        EXPECT_EQ(exercises[static_cast<std::size_t>(i)].id, "norm-" + std::to_string(i + 1));
        EXPECT_EQ(exercises[static_cast<std::size_t>(i + 3)].problem.kind, Kind::Combine);
    }
}

TEST(Generators, CanonicalKeyTellsProblemsApart) {
    Problem a;
    a.kind = Kind::Norm;
    a.quaternions = {{Number(1), Number(0), Number(2), Number(-3)}};
    Problem b = a;
    EXPECT_EQ(canonical_key(a), canonical_key(b));
    b.quaternions[0].z = Number(Rational(-3, 2));
    EXPECT_NE(canonical_key(a), canonical_key(b));
    b = a;
    b.kind = Kind::Length;
    EXPECT_NE(canonical_key(a), canonical_key(b));
    b = a;
    b.quaternions[0].y = Number(Exact::sqrt_of(2));
    EXPECT_NE(canonical_key(a), canonical_key(b));
    // rotate by q and by axis + angle are different exercises.
    Problem by_q;
    by_q.kind = Kind::Rotate;
    by_q.quaternions = {rotation_quaternion({Number(1), Number(0), Number(0)}, Angle::from_degrees(Number(90)))};
    by_q.vector = Vec3{Number(0), Number(1), Number(2)};
    Problem by_axis;
    by_axis.kind = Kind::Rotate;
    by_axis.axis = Vec3{Number(1), Number(0), Number(0)};
    by_axis.angle = Angle::from_degrees(Number(90));
    by_axis.vector = by_q.vector;
    EXPECT_NE(canonical_key(by_q), canonical_key(by_axis));
}

TEST(ResolveSections, SlugsChapterNumbersKindsAndAll) {
    using V = std::vector<std::string>;
    EXPECT_EQ(resolve_sections({"product", "inverse"}, generator_spec()), (V{"product", "inverse"}));
    EXPECT_EQ(resolve_sections({"5.c"}, generator_spec()), (V{"product"}));
    EXPECT_EQ(resolve_sections({"5"}, generator_spec()), (V{"dot", "sums", "product"}));
    EXPECT_EQ(resolve_sections({"2"}, generator_spec()), (V{"norm", "normalize"}));
    EXPECT_EQ(resolve_sections({"9.b", "10"}, generator_spec()), (V{"rotate", "matrix"}));
    EXPECT_EQ(resolve_sections({"length"}, generator_spec()), (V{"norm:length"}));
    EXPECT_EQ(resolve_sections({"length", "norm"}, generator_spec()), (V{"norm"}));
    EXPECT_EQ(resolve_sections({"combine", "add"}, generator_spec()), (V{"sums"}));
    EXPECT_EQ(resolve_sections({"combine", " product "}, generator_spec()), (V{"sums:combine", "product"}));
    EXPECT_EQ(resolve_sections({"rodrigues", "exp"}, generator_spec()), (V{"matrix:rodrigues", "exponential"}));
    EXPECT_EQ(resolve_sections({"norm:length"}, generator_spec()), (V{"norm:length"}));
    EXPECT_EQ(resolve_sections({"sums:combine+add"}, generator_spec()), (V{"sums"}));
    // `all` and chapter numbers leave out the optional sections, units, compose, from-matrix, axis-angle and word-problems.
    V chapter = all_slugs();
    std::erase(chapter, "units");
    std::erase(chapter, "compose");
    std::erase(chapter, "from-matrix");
    std::erase(chapter, "word-problems");
    std::erase(chapter, "axis-angle");
    EXPECT_EQ(resolve_sections({"all"}, generator_spec()), chapter);
    EXPECT_EQ(resolve_sections({"rotate", "all"}, generator_spec()).front(), "rotate");
    EXPECT_EQ(resolve_sections({"rotate", "all"}, generator_spec()).size(), 14u);
    EXPECT_EQ(resolve_sections({"1"}, generator_spec()), (V{"parts"}));
    EXPECT_EQ(resolve_sections({"6"}, generator_spec()), (V{"rotation"}));
    EXPECT_EQ(resolve_sections({"all", "compose"}, generator_spec()).back(), "compose");
    EXPECT_EQ(resolve_sections({"units", "compose"}, generator_spec()), (V{"units", "compose"}));
    EXPECT_EQ(resolve_sections({"10", "from-matrix"}, generator_spec()), (V{"matrix", "from-matrix"}));
    EXPECT_EQ(resolve_sections({"6", "axis-angle"}, generator_spec()), (V{"rotation", "axis-angle"}));
}

TEST(ResolveSections, UnknownNamesListTheValidOnes) {
    try {
        resolve_sections({"product", "quaternion"}, generator_spec());
        FAIL() << "unknown name accepted";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("unknown section 'quaternion'"), std::string::npos) << message;
        for (const char* valid : {"all", "parts", "matrix", "5.c", "9.a", "length", "from-parts", "rodrigues"}) {
            EXPECT_NE(message.find(valid), std::string::npos) << valid << " missing from: " << message;
        }
    }
    EXPECT_THROW(resolve_sections({}, generator_spec()), Error);
    EXPECT_THROW(resolve_sections({""}, generator_spec()), Error);
    EXPECT_THROW(resolve_sections({"5.d"}, generator_spec()), Error);
    EXPECT_THROW(resolve_sections({"sums:rotation"}, generator_spec()), Error);
}

TEST(ResolveSections, SelectorsParseBack) {
    const SectionSelection s = parse_section_selector("sums:combine", generator_spec());
    EXPECT_EQ(s.slug, "sums");
    EXPECT_EQ(s.kinds, std::vector<Kind>{Kind::Combine});
    EXPECT_EQ(parse_section_selector("matrix", generator_spec()).kinds, (std::vector<Kind>{Kind::Matrix, Kind::Rodrigues}));
    EXPECT_THROW(parse_section_selector("matrix:norm", generator_spec()), Error);
    EXPECT_THROW(parse_section_selector("nosuch:norm", generator_spec()), Error);
}

} // namespace
} // namespace qtutor
