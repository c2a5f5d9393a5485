// The data the nodes and edges carry, and the actions their controls call.
import { createContext } from "react";
import type { Edge, Node } from "@xyflow/react";
import type { StepStats } from "../protocol";
import type { BoxModel, JumpModel, Wire } from "./model";
import type { LaneLayout } from "./layout";
import type { OuterPorts } from "./collapse";

export type BreakpointState = "none" | "on" | "off";

/** A box's run state; one object per distinct state, reused while it stays the same. */
export interface BoxRun {
  next: boolean;
  last: boolean;
  error: boolean;
  bp: BreakpointState;
  bypassed: boolean;
  stats: StepStats | null;
}

export type BoxData = { box: BoxModel; run: BoxRun };
export type LaneData = { lane: LaneLayout; selected: boolean };
export type CollapsedData = { line: string; ports: OuterPorts; count: number; run: BoxRun };
export type WireData = { wire: Wire; label: string | null; changed: boolean };
export type JumpData = { jump: JumpModel };

export type BoxNode = Node<BoxData, "box">;
export type LaneNode = Node<LaneData, "lane">;
export type CollapsedNode = Node<CollapsedData, "collapsed">;
export type AnyNode = BoxNode | LaneNode | CollapsedNode;
export type WireEdge = Edge<WireData, "wire">;
export type JumpEdge = Edge<JumpData, "jump">;
export type AnyEdge = WireEdge | JumpEdge;

export interface GraphActions {
  toggleBreakpoint(instance: string, remove: boolean): void;
  toggleBypass(instance: string): void;
  /** Renames; returns why not, or null once the edit is made. */
  rename(from: string, to: string): string | null;
  inspect(instance: string, outlet: string): void;
  toggleCollapse(line: string): void;
  selectLine(line: string): void;
}

const noop = () => {};
export const ActionsContext = createContext<GraphActions>({
  toggleBreakpoint: noop,
  toggleBypass: noop,
  rename: () => null,
  inspect: noop,
  toggleCollapse: noop,
  selectLine: noop,
});

export const NO_RUN: BoxRun = Object.freeze({ next: false, last: false, error: false, bp: "none", bypassed: false, stats: null }) as BoxRun;
