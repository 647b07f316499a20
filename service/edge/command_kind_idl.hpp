// The IDL's CommandKind and the simulator's, for the service programs' DDS conversion files
// (the only files that include the generated types).
#pragma once

#include "atc/simulator/atc_command.hpp"
#include "atm.h"

namespace atc::service::edge {

inline simulator::CommandKind kind_of(atm::CommandKind k) {
  switch (k) {
    case atm::CMD_CLIMB:
      return simulator::CommandKind::kClimb;
    case atm::CMD_DESCEND:
      return simulator::CommandKind::kDescend;
    case atm::CMD_SPEED_UP:
      return simulator::CommandKind::kSpeedUp;
    case atm::CMD_SLOW_DOWN:
      return simulator::CommandKind::kSlowDown;
    case atm::CMD_DIRECT_TO:
      return simulator::CommandKind::kDirectTo;
    case atm::CMD_OFFSET_LEFT:
      return simulator::CommandKind::kOffsetLeft;
    case atm::CMD_OFFSET_RIGHT:
      return simulator::CommandKind::kOffsetRight;
    case atm::CMD_RESUME:
      return simulator::CommandKind::kResume;
    case atm::CMD_NONE:
      break;
  }
  return simulator::CommandKind::kNone;
}

inline atm::CommandKind idl_kind(simulator::CommandKind k) {
  switch (k) {
    case simulator::CommandKind::kClimb:
      return atm::CMD_CLIMB;
    case simulator::CommandKind::kDescend:
      return atm::CMD_DESCEND;
    case simulator::CommandKind::kSpeedUp:
      return atm::CMD_SPEED_UP;
    case simulator::CommandKind::kSlowDown:
      return atm::CMD_SLOW_DOWN;
    case simulator::CommandKind::kDirectTo:
      return atm::CMD_DIRECT_TO;
    case simulator::CommandKind::kOffsetLeft:
      return atm::CMD_OFFSET_LEFT;
    case simulator::CommandKind::kOffsetRight:
      return atm::CMD_OFFSET_RIGHT;
    case simulator::CommandKind::kResume:
      return atm::CMD_RESUME;
    case simulator::CommandKind::kNone:
      break;
  }
  return atm::CMD_NONE;
}

}  // namespace atc::service::edge
