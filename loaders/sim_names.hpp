#pragma once
// The names sim's choices have in the configuration files (world.yaml,
// scenarios.yaml, baseline.yaml; docs/MODEL.md): one table per enum, so the
// loader reads a value, never compares a string, and a message lists the
// names from the same table.
#include "base/enum_names.hpp"
#include "sim/controller.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace micro3d {

inline constexpr EnumNames<MotionRules::SpeedLaw, 2> kSpeedLawNames{
    {{MotionRules::SpeedLaw::kDesiredSpeed, "desired-speed"},
     {MotionRules::SpeedLaw::kTopSpeed, "top-speed"}}};
inline constexpr EnumNames<MotionRules::TurnLaw, 2> kTurnLawNames{
    {{MotionRules::TurnLaw::kRate, "rate"}, {MotionRules::TurnLaw::kSlerp, "slerp"}}};
inline constexpr EnumNames<MotionRules::VerticalLaw, 2> kVerticalLawNames{
    {{MotionRules::VerticalLaw::kHeading, "heading"},
     {MotionRules::VerticalLaw::kAltitudeTarget, "altitude-target"}}};
inline constexpr EnumNames<MotionRules::AltitudeClamp, 2> kAltitudeClampNames{
    {{MotionRules::AltitudeClamp::kBox, "box"}, {MotionRules::AltitudeClamp::kNone, "none"}}};
inline constexpr EnumNames<MotionRules::Arrival, 2> kArrivalNames{
    {{MotionRules::Arrival::kNone, "none"}, {MotionRules::Arrival::kCoast, "coast"}}};
inline constexpr EnumNames<ChromosomeDecoder, 2> kDecoderNames{
    {{ChromosomeDecoder::kPaper, "paper"}, {ChromosomeDecoder::kFastEcslent, "fastecslent"}}};
inline constexpr EnumNames<InfluenceOwnership, 2> kOwnershipNames{
    {{InfluenceOwnership::kEnemyMap, "enemy-map"}, {InfluenceOwnership::kOwnMap, "own-map"}}};
inline constexpr EnumNames<FirstRebuild, 2> kFirstRebuildNames{
    {{FirstRebuild::kStart, "start"}, {FirstRebuild::kAfterInterval, "after-interval"}}};
inline constexpr EnumNames<TieBreak, 2> kTieBreakNames{
    {{TieBreak::kCentroid, "centroid"}, {TieBreak::kEntityOrder, "entity-order"}}};
inline constexpr EnumNames<WeaponRules::CooldownClock, 2> kCooldownClockNames{
    {{WeaponRules::CooldownClock::kAlways, "always"},
     {WeaponRules::CooldownClock::kWhileEngaged, "engaged"}}};
inline constexpr EnumNames<bool, 2> kWeaponStartNames{{{false, "ready"}, {true, "loaded"}}};
inline constexpr EnumNames<bool, 2> kOnFireNames{{{false, "keep-moving"}, {true, "stop"}}};
inline constexpr EnumNames<WeaponRules::Targeting, 2> kTargetingNames{
    {{WeaponRules::Targeting::kNearest, "nearest"},
     {WeaponRules::Targeting::kClosestEver, "closest-ever"}}};
inline constexpr EnumNames<WeaponRules::CooldownReset, 2> kCooldownResetNames{
    {{WeaponRules::CooldownReset::kCarry, "carry"},
     {WeaponRules::CooldownReset::kRestart, "restart"}}};
inline constexpr EnumNames<TargetLaw, 2> kTargetLawNames{
    {{TargetLaw::kBounded, "bounded"}, {TargetLaw::kFastEcslent, "fastecslent"}}};
inline constexpr EnumNames<TargetSign, 2> kTargetSignNames{
    {{TargetSign::kGene, "gene"}, {TargetSign::kAttract, "attract"}}};
inline constexpr EnumNames<Side, 2> kSideNames{{{kPlayer, "player"}, {kOpponent, "opponent"}}};
inline constexpr EnumNames<Shape, 4> kShapeNames{{{Shape::kClump, "clump"},
                                                  {Shape::kCloud, "cloud"},
                                                  {Shape::kCube, "cube"},
                                                  {Shape::kSpread, "spread"}}};
inline constexpr EnumNames<bool, 2> kCentringNames{{{false, "group"}, {true, "ground"}}};
inline constexpr EnumNames<TargetRule, 2> kTargetRuleNames{
    {{TargetRule::kInfluenceMap, "influence-map"}, {TargetRule::kNearestEnemy, "nearest-enemy"}}};

}  // namespace micro3d
