// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QChar>
#include <QString>
#include <QStringView>

#include <array>
#include <cstdint>
#include <optional>

/**
 * The rock-paper-scissors vocabulary of the Dextra hand (paper Sec. III-A.2, Fig. 2):
 * motor 1 pulls index and middle finger, motor 2 the ring and little finger and the thumb.
 * Both flexed = rock, both extended = paper, motor 1 extended + motor 2 flexed = scissors.
 * Pure functions, no I/O.
 */
namespace dextra::play {

enum class Symbol : std::uint8_t { Rock = 0, Paper = 1, Scissors = 2 };

inline constexpr std::array<Symbol, 3> kSymbols{Symbol::Rock, Symbol::Paper, Symbol::Scissors};

/// "rock", "paper", "scissors" (the wire and file spelling; never translated).
QString symbolName(Symbol s);
/// "rock"/"paper"/"scissors" or the letters r/p/s, case-insensitive, surrounding spaces ignored.
std::optional<Symbol> symbolFromName(QStringView text);
/// R/P/S keys (either case); anything else is nullopt.
std::optional<Symbol> symbolFromKey(QChar key);

/// The symbol that beats `s`: paper beats rock, scissors beat paper, rock beats scissors.
Symbol beaterOf(Symbol s);
/// The symbol `s` beats.
Symbol beatenBy(Symbol s);

/// A throw as seen from the hand.
enum class Outcome : std::uint8_t { HandWins, Tie, HumanWins };
Outcome outcome(Symbol hand, Symbol human);
QString outcomeName(Outcome o); ///< "hand", "tie", "human"

/// The published ESP32 gesture firmware's one-byte commands: '1' paper, '2' scissors, '3' rock.
char firmwareCommand(Symbol s);
std::optional<Symbol> symbolFromFirmwareCommand(char c);

/// The hand's shape for a symbol: which motor pulls (flexes); index 0 = motor 1 (index + middle finger).
struct HandShape
{
    bool motor1Flexed = false;
    bool motor2Flexed = false;
    bool flexed(int motorIndex) const { return motorIndex == 0 ? motor1Flexed : motor2Flexed; }
};
HandShape shapeOf(Symbol s);

} // namespace dextra::play
