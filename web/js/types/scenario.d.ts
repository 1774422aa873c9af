// The scenario document's types under the names the page has always
// imported them by. Nothing is declared here: every type is ts-rs's
// declaration of the Rust type (./generated, `bash scripts/gen-types.sh`;
// web/README.md, "Types"), so a misspelt field in the page is a type error
// and a field added in Rust reaches the page's type check by itself.

export type {
  ControllerEntry, ControllerInfo, ControllerKind, Curves, Explanation, FuzzyController, FuzzySet, Limits,
  Memberships, NamedController, Obstacle, Plan, PlannerConfig, PlannerMode, Point, Pose, RobotParams, Rule,
  SaturationParams, Scenario, Shape,
} from './generated/index.js';
/** The rule viewer at one heading error: the core's `Explanation`. */
export type { Explanation as Activations } from './generated/index.js';
