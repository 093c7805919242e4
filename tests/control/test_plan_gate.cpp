// PlanGate: one planner, answers to real requests only, in order, fresh.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <stdexcept>

#include "footfall/control/plan_gate.hpp"

namespace footfall::control {
namespace {

WriterId Writer(std::uint8_t tag) {
  WriterId w;
  w.bytes.fill(0x10);
  w.bytes[15] = tag;
  return w;
}

PlanHeader Plan(std::uint32_t seq, std::uint32_t rev, const WriterId& w, double stamp) {
  PlanHeader h;
  h.request_seq = seq;
  h.revision = rev;
  h.writer = w;
  h.stamp_s = stamp;
  h.map_stamp_s = stamp - 0.03;
  return h;
}

bool Says(const GateResult& r, const char* text) { return std::strstr(r.why.reason, text) != nullptr; }

TEST(PlanGate, FirstWriterBindsAndAnotherIsRefusedWhileItIsAlive) {
  PlanGate gate;
  gate.NoteRequest(1, 10.0);
  const GateResult a = gate.Admit(Plan(1, 0, Writer(1), 10.0), 10.001);
  ASSERT_TRUE(a) << a.why.reason;
  EXPECT_TRUE(a.first_bind);
  // Another writer replays the live request with a higher revision.
  const GateResult b = gate.Admit(Plan(1, 1, Writer(2), 10.1), 10.101);
  EXPECT_EQ(b.verdict, GateResult::kRefuse);
  EXPECT_TRUE(b.foreign);
  EXPECT_TRUE(Says(b, "second planner")) << b.why.reason;
  EXPECT_EQ(gate.foreign_plans(), 1u);
  EXPECT_EQ(gate.last_foreign(), Writer(2));
  // The bound planner's own revision still passes.
  EXPECT_TRUE(gate.Admit(Plan(1, 1, Writer(1), 10.2), 10.201));
}

TEST(PlanGate, AnotherWriterTakesOverOnlyAfterTheBoundOneWasSilent) {
  PlanGate gate;  // rebind_after_s 1.0
  gate.NoteRequest(5, 1.0);
  ASSERT_TRUE(gate.Admit(Plan(5, 0, Writer(1), 1.0), 1.0));
  gate.NoteRequest(6, 1.0);
  EXPECT_EQ(gate.Admit(Plan(6, 0, Writer(2), 1.9), 1.9).verdict, GateResult::kRefuse);  // 0.9 s of silence
  // The refused answer of a non-OK status never takes over, even after the silence.
  PlanHeader failed = Plan(6, 0, Writer(2), 2.5);
  failed.ok = false;
  EXPECT_EQ(gate.Admit(failed, 2.5).verdict, GateResult::kRefuse);
  const GateResult r = gate.Admit(Plan(6, 0, Writer(2), 2.5), 2.5);
  ASSERT_TRUE(r) << r.why.reason;
  EXPECT_TRUE(r.rebound);
  EXPECT_EQ(gate.planner(), Writer(2));
  // Now the old writer is the foreign one.
  EXPECT_EQ(gate.Admit(Plan(6, 1, Writer(1), 2.6), 2.6).verdict, GateResult::kRefuse);
}

TEST(PlanGate, RefusedOrIgnoredAnswersOfTheBoundPlannerKeepItAlive) {
  PlanGate gate;
  gate.NoteRequest(1, 1.0);
  ASSERT_TRUE(gate.Admit(Plan(1, 0, Writer(1), 1.0), 1.0));
  gate.NoteRequest(2, 1.1);
  EXPECT_NEAR(gate.silence_s(1.7), 0.6, 1e-12);  // request 2 unanswered since 1.1 s
  // A refused answer (stamped 1.8 s ago) still answers it.
  EXPECT_EQ(gate.Admit(Plan(2, 0, Writer(1), 0.0), 1.8).verdict, GateResult::kRefuse);
  EXPECT_EQ(gate.silence_s(2.0), 0.0);
  gate.NoteRequest(3, 2.0);
  // A late duplicate of an older answer is ignored, and does not answer request 3.
  EXPECT_EQ(gate.Admit(Plan(1, 0, Writer(1), 2.8), 2.8).verdict, GateResult::kIgnore);
  EXPECT_NEAR(gate.silence_s(2.9), 0.9, 1e-12);
  // So another writer cannot take over at 2.9 s (0.9 s unanswered), and can at 3.1 s.
  EXPECT_EQ(gate.Admit(Plan(3, 0, Writer(2), 2.9), 2.9).verdict, GateResult::kRefuse);
  EXPECT_TRUE(gate.Admit(Plan(3, 0, Writer(2), 3.1), 3.1).rebound);
}

// Seen in the two-host fault test: the bound planner answered request 1, the robot asked
// nothing for 1.5 s (standing before its start), and a forger's copy of the answer to
// request 2 arrived first: counted as silence, it took over and the robot fell. Time in
// which nothing was asked is not silence.
TEST(PlanGate, TimeWithoutRequestsIsNotSilence) {
  PlanGate gate;  // rebind_after_s 1.0
  gate.NoteRequest(1, 1.0);
  ASSERT_TRUE(gate.Admit(Plan(1, 0, Writer(1), 1.0), 1.0));
  EXPECT_EQ(gate.silence_s(2.5), 0.0);
  gate.NoteRequest(2, 2.5);
  const GateResult forged = gate.Admit(Plan(2, 0, Writer(2), 2.501), 2.501);
  EXPECT_EQ(forged.verdict, GateResult::kRefuse);
  EXPECT_TRUE(forged.foreign);
  EXPECT_TRUE(gate.Admit(Plan(2, 0, Writer(1), 2.502), 2.502));
  EXPECT_EQ(gate.planner(), Writer(1));
}

// A revision changes a plan its writer gave: from a writer that gave none it binds nothing,
// first or after a silence; nor does a replayed answer to an older request.
TEST(PlanGate, OnlyAFirstAnswerToTheNewestRequestBindsAWriter) {
  PlanGate gate;
  gate.NoteRequest(1, 1.0);
  const GateResult rev = gate.Admit(Plan(1, 1, Writer(2), 1.0), 1.0);
  EXPECT_EQ(rev.verdict, GateResult::kRefuse);
  EXPECT_TRUE(Says(rev, "only a first answer")) << rev.why.reason;
  EXPECT_FALSE(gate.bound());
  ASSERT_TRUE(gate.Admit(Plan(1, 0, Writer(1), 1.0), 1.0).first_bind);
  gate.NoteRequest(2, 2.0);
  gate.NoteRequest(3, 2.5);
  // Writer 1 has left request 2 unanswered for 2.5 s at 4.5 s: silent.
  EXPECT_NEAR(gate.silence_s(4.5), 2.5, 1e-12);
  EXPECT_TRUE(gate.Admit(Plan(3, 1, Writer(2), 4.5), 4.5).foreign) << "a revision took over";
  EXPECT_TRUE(gate.Admit(Plan(2, 0, Writer(2), 4.5), 4.5).foreign) << "an answer to an older request took over";
  const GateResult take = gate.Admit(Plan(3, 0, Writer(2), 4.5), 4.5);
  ASSERT_TRUE(take) << take.why.reason;
  EXPECT_TRUE(take.rebound);
  EXPECT_EQ(gate.silence_s(4.6), 0.0);
}

TEST(PlanGate, OnlyAnswersToRequestsThatWereMade) {
  PlanGate gate;
  EXPECT_EQ(gate.Admit(Plan(1, 0, Writer(1), 1.0), 1.0).verdict, GateResult::kRefuse);  // no request yet
  gate.NoteRequest(3, 1.0);
  const GateResult r = gate.Admit(Plan(4, 0, Writer(1), 1.0), 1.0);
  EXPECT_EQ(r.verdict, GateResult::kRefuse);
  EXPECT_TRUE(Says(r, "never made")) << r.why.reason;
  EXPECT_FALSE(gate.bound()) << "a refused plan must not bind its writer";
  EXPECT_EQ(gate.Admit(Plan(0, 0, Writer(1), 1.0), 1.0).verdict, GateResult::kRefuse);
  EXPECT_TRUE(gate.Admit(Plan(3, 0, Writer(1), 1.0), 1.0));
}

TEST(PlanGate, LateDuplicateAndOutOfOrderPlansAreIgnored) {
  PlanGate gate;
  gate.NoteRequest(8, 1.0);
  ASSERT_TRUE(gate.Admit(Plan(7, 0, Writer(1), 1.0), 1.0));
  ASSERT_TRUE(gate.Admit(Plan(8, 0, Writer(1), 1.1), 1.1));
  GateResult late = gate.Admit(Plan(7, 1, Writer(1), 1.2), 1.2);  // a revision of the older request
  EXPECT_EQ(late.verdict, GateResult::kIgnore);
  EXPECT_TRUE(Says(late, "late plan")) << late.why.reason;
  ASSERT_TRUE(gate.Admit(Plan(8, 2, Writer(1), 1.3), 1.3));
  EXPECT_EQ(gate.Admit(Plan(8, 2, Writer(1), 1.3), 1.31).verdict, GateResult::kIgnore);  // duplicate
  const GateResult old_rev = gate.Admit(Plan(8, 1, Writer(1), 1.25), 1.32);               // reordered
  EXPECT_EQ(old_rev.verdict, GateResult::kIgnore);
  EXPECT_TRUE(Says(old_rev, "not newer")) << old_rev.why.reason;
  EXPECT_TRUE(gate.Admit(Plan(8, 3, Writer(1), 1.33), 1.33));
}

TEST(PlanGate, StaleFutureAndOldMapStampsAreRefused) {
  PlanGate gate;  // max_plan_age 0.5 s, max_future 0.05 s, max_map_age 1.0 s
  gate.NoteRequest(2, 10.0);
  const GateResult stale = gate.Admit(Plan(1, 0, Writer(1), 0.0), 10.0);  // stamped 10 s ago
  EXPECT_EQ(stale.verdict, GateResult::kRefuse);
  EXPECT_TRUE(Says(stale, "stale plan")) << stale.why.reason;
  const GateResult future = gate.Admit(Plan(1, 0, Writer(1), 10.2), 10.0);
  EXPECT_TRUE(Says(future, "in the future")) << future.why.reason;
  PlanHeader old_map = Plan(1, 0, Writer(1), 10.0);
  old_map.map_stamp_s = 8.5;
  const GateResult map = gate.Admit(old_map, 10.0);
  EXPECT_TRUE(Says(map, "map 1.500 s old")) << map.why.reason;
  PlanHeader nan = Plan(1, 0, Writer(1), std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(gate.Admit(nan, 10.0).verdict, GateResult::kRefuse);
  EXPECT_FALSE(gate.bound());
  // A failed answer carries no map to judge.
  PlanHeader failed = Plan(1, 0, Writer(1), 10.0);
  failed.ok = false;
  failed.map_stamp_s = 0.0;
  EXPECT_TRUE(gate.Admit(failed, 10.0));
  EXPECT_TRUE(gate.Admit(Plan(2, 0, Writer(1), 10.0), 10.01));
}

// The adapter checks a plan's content after the gate: a plan refused there is never
// committed, so the same request and revision with good content still passes.
TEST(PlanGate, OnlyCommittedPlansBindAndAdvanceTheOrder) {
  PlanGate gate;
  gate.NoteRequest(1, 1.0);
  ASSERT_TRUE(gate.Check(Plan(1, 0, Writer(1), 1.0), 1.0));
  EXPECT_FALSE(gate.bound());
  ASSERT_TRUE(gate.Check(Plan(1, 0, Writer(2), 1.0), 1.0)) << "nothing is bound before a commit";
  gate.Commit(Plan(1, 0, Writer(2), 1.0), 1.0);
  EXPECT_EQ(gate.planner(), Writer(2));
  EXPECT_EQ(gate.Check(Plan(1, 0, Writer(2), 1.1), 1.1).verdict, GateResult::kIgnore);
}

TEST(PlanGate, ResetForgetsTheBinding) {
  PlanGate gate;
  gate.NoteRequest(1, 1.0);
  ASSERT_TRUE(gate.Admit(Plan(1, 0, Writer(1), 1.0), 1.0));
  gate.Reset();
  EXPECT_FALSE(gate.bound());
  gate.NoteRequest(1, 1.0);
  EXPECT_TRUE(gate.Admit(Plan(1, 0, Writer(2), 1.1), 1.1).first_bind);
}

TEST(PlanGate, BadOptionsAreRefusedByName) {
  PlanGateOptions o;
  o.max_plan_age_s = 0.0;
  EXPECT_THROW({ PlanGate g(o); }, std::invalid_argument);
  o = PlanGateOptions();
  o.rebind_after_s = std::numeric_limits<double>::infinity();
  try {
    PlanGate g(o);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rebind_after_s"), std::string::npos);
  }
}

TEST(PlanGate, WriterIdPrintsLikeAGuid) {
  char buf[48];
  EXPECT_STREQ(Writer(0xab).Format(buf), "10.10.10.10.10.10.10.10.10.10.10.10|10.10.10.ab");
}

}  // namespace
}  // namespace footfall::control
