// SPDX-License-Identifier: GPL-3.0-or-later
// Symbols and the vote window (paper Fig. 2: majority over the last five predictions).
#include "dextra/play/symbol.h"
#include "dextra/play/vote.h"

#include <gtest/gtest.h>

#include <vector>

using namespace dextra::play;

namespace {
constexpr Symbol R = Symbol::Rock;
constexpr Symbol P = Symbol::Paper;
constexpr Symbol S = Symbol::Scissors;
} // namespace

TEST(Symbol, BeatingCycleAndOutcomes)
{
    EXPECT_EQ(beaterOf(R), P);
    EXPECT_EQ(beaterOf(P), S);
    EXPECT_EQ(beaterOf(S), R);
    for (Symbol s : kSymbols) {
        EXPECT_EQ(beatenBy(beaterOf(s)), s);
        EXPECT_EQ(outcome(s, s), Outcome::Tie);
        EXPECT_EQ(outcome(beaterOf(s), s), Outcome::HandWins);
        EXPECT_EQ(outcome(s, beaterOf(s)), Outcome::HumanWins);
    }
}

TEST(Symbol, FirmwareBytesAreThePublishedOnes)
{
    // The ESP32 gesture firmware: '1' paper, '2' scissors, '3' rock.
    EXPECT_EQ(firmwareCommand(P), '1');
    EXPECT_EQ(firmwareCommand(S), '2');
    EXPECT_EQ(firmwareCommand(R), '3');
    for (Symbol s : kSymbols)
        EXPECT_EQ(symbolFromFirmwareCommand(firmwareCommand(s)), s);
    EXPECT_FALSE(symbolFromFirmwareCommand('0'));
    EXPECT_FALSE(symbolFromFirmwareCommand('4'));
}

TEST(Symbol, PosesMatchTheHand)
{
    // Motor 1 = index + middle; rock both flexed, paper both extended, scissors 1 ext + 2 flex.
    EXPECT_TRUE(shapeOf(R).motor1Flexed && shapeOf(R).motor2Flexed);
    EXPECT_TRUE(!shapeOf(P).motor1Flexed && !shapeOf(P).motor2Flexed);
    EXPECT_TRUE(!shapeOf(S).motor1Flexed && shapeOf(S).motor2Flexed);
}

TEST(Symbol, NamesKeysAndLetters)
{
    for (Symbol s : kSymbols)
        EXPECT_EQ(symbolFromName(symbolName(s)), s);
    EXPECT_EQ(symbolFromName(u" ROCK "), R);
    EXPECT_EQ(symbolFromName(u"s"), S);
    EXPECT_FALSE(symbolFromName(u"lizard"));
    EXPECT_FALSE(symbolFromName(u""));
    EXPECT_FALSE(symbolFromName(u"x"));
    EXPECT_EQ(symbolFromKey(QLatin1Char('r')), R);
    EXPECT_EQ(symbolFromKey(QLatin1Char('P')), P);
    EXPECT_EQ(symbolFromKey(QLatin1Char('S')), S);
    EXPECT_FALSE(symbolFromKey(QLatin1Char('q')));
}

TEST(Vote, EmptyWindowHasNoWinner)
{
    for (MajorityRule rule : {MajorityRule::Plurality, MajorityRule::Absolute}) {
        const VoteResult r = vote({}, rule);
        EXPECT_FALSE(r.symbol);
        EXPECT_EQ(r.size, 0);
    }
}

// Every composition of a five-window (counts r+p+s = 5) under both rules: the winner is the
// unique top count, the absolute rule needs ≥ 3, and plurality ties go to the latest vote.
TEST(Vote, EveryCompositionOfFive)
{
    int cases = 0;
    for (int r = 0; r <= 5; ++r) {
        for (int p = 0; r + p <= 5; ++p) {
            const int s = 5 - r - p;
            // Two orders per composition: R…P…S and S…P…R, so the latest symbol differs.
            for (int order = 0; order < 2; ++order) {
                std::vector<Symbol> w;
                const std::vector<std::pair<Symbol, int>> groups =
                    order == 0 ? std::vector<std::pair<Symbol, int>>{{R, r}, {P, p}, {S, s}}
                               : std::vector<std::pair<Symbol, int>>{{S, s}, {P, p}, {R, r}};
                for (const auto &[sym, n] : groups)
                    w.insert(w.end(), std::size_t(n), sym);
                const int top = std::max({r, p, s});
                const VoteResult plural = vote(w, MajorityRule::Plurality);
                const VoteResult absolute = vote(w, MajorityRule::Absolute);
                EXPECT_EQ(plural.votesFor(R), r);
                EXPECT_EQ(plural.votesFor(P), p);
                EXPECT_EQ(plural.votesFor(S), s);
                ASSERT_TRUE(plural.symbol);
                EXPECT_EQ(plural.votesFor(*plural.symbol), top);
                const int leaders = (r == top) + (p == top) + (s == top);
                EXPECT_EQ(plural.tieBroken, leaders > 1);
                if (leaders > 1) {
                    // The latest vote among the leaders: scan from the end.
                    Symbol expected = w.back();
                    for (auto it = w.rbegin(); it != w.rend(); ++it)
                        if (plural.votesFor(*it) == top) {
                            expected = *it;
                            break;
                        }
                    EXPECT_EQ(*plural.symbol, expected) << r << p << s << " order " << order;
                }
                if (top >= 3) {
                    ASSERT_TRUE(absolute.symbol);
                    EXPECT_EQ(absolute.votesFor(*absolute.symbol), top);
                    EXPECT_EQ(*absolute.symbol, *plural.symbol);
                } else {
                    EXPECT_FALSE(absolute.symbol) << r << p << s;
                }
                ++cases;
            }
        }
    }
    EXPECT_EQ(cases, 42);
}

TEST(Vote, PluralityTieGoesToTheMostRecentLeader)
{
    // 2-2-1: rock rock paper paper scissors → the leaders are rock and paper; paper is newer.
    EXPECT_EQ(*vote(std::vector<Symbol>{R, R, P, P, S}, MajorityRule::Plurality).symbol, P);
    // paper paper rock rock scissors → rock is newer.
    EXPECT_EQ(*vote(std::vector<Symbol>{P, P, R, R, S}, MajorityRule::Plurality).symbol, R);
    // interleaved: R P R P S → P's latest vote (index 3) is after R's (index 2).
    EXPECT_EQ(*vote(std::vector<Symbol>{R, P, R, P, S}, MajorityRule::Plurality).symbol, P);
    // 1-1-1 in a window of three: the newest.
    EXPECT_EQ(*vote(std::vector<Symbol>{S, R, P}, MajorityRule::Plurality).symbol, P);
    // Even window 2-2 under the absolute rule: nobody has more than half.
    EXPECT_FALSE(vote(std::vector<Symbol>{R, R, P, P}, MajorityRule::Absolute).symbol);
    EXPECT_EQ(*vote(std::vector<Symbol>{R, R, R, P}, MajorityRule::Absolute).symbol, R);
}

TEST(Vote, WindowLengthsOneToSeven)
{
    for (int n = 1; n <= 7; ++n) {
        VoteWindow w(n);
        EXPECT_EQ(w.length(), n);
        for (int i = 0; i < n - 1; ++i)
            w.push(R);
        EXPECT_FALSE(w.full());
        w.push(P);
        EXPECT_TRUE(w.full());
        // n − 1 rocks and one paper.
        const VoteResult plural = w.result(MajorityRule::Plurality);
        EXPECT_EQ(*plural.symbol, n <= 2 ? P : R) << n;
        const VoteResult absolute = w.result(MajorityRule::Absolute);
        if (n == 1) {
            EXPECT_EQ(*absolute.symbol, P);
        } else if (n == 2) {
            EXPECT_FALSE(absolute.symbol);
        } else {
            EXPECT_EQ(*absolute.symbol, R);
        }
        // Push n papers: the rocks slide out.
        for (int i = 0; i < n; ++i)
            w.push(P);
        EXPECT_EQ(w.size(), n);
        EXPECT_EQ(w.result(MajorityRule::Plurality).votesFor(P), n);
    }
}

TEST(Vote, LengthIsClampedAndShrinkingDropsTheOldest)
{
    VoteWindow w(0);
    EXPECT_EQ(w.length(), VoteWindow::kMinLength);
    w.setLength(1000);
    EXPECT_EQ(w.length(), VoteWindow::kMaxLength);
    w.setLength(5);
    for (Symbol s : {R, R, R, P, P})
        w.push(s);
    w.setLength(2);
    EXPECT_EQ(w.size(), 2);
    EXPECT_EQ(*w.result(MajorityRule::Absolute).symbol, P);
}

TEST(Vote, RuleNames)
{
    EXPECT_EQ(majorityRuleFromName(majorityRuleName(MajorityRule::Absolute)), MajorityRule::Absolute);
    EXPECT_EQ(majorityRuleFromName(u"Plurality"), MajorityRule::Plurality);
    EXPECT_FALSE(majorityRuleFromName(u"most"));
}
