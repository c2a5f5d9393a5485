// The 3D view's level-of-detail builds, off the page's main thread: building one for a million
// vertices takes hundreds of milliseconds, during which the page could neither take frames off
// the socket nor draw. Bundled on its own (build.mjs) as assets/lod_worker.js; lod_builder.ts
// is the page's side. The arrays come in as copies the worker owns and go back transferred.

import { lodOfMesh, type LodInput, type LodOfMesh } from "./lod";

export interface LodJob {
  ticket: number;
  input: LodInput;
}

export interface LodReply {
  ticket: number;
  build: LodOfMesh;
}

/** The part of a dedicated worker's global scope used here (the DOM library has no worker types). */
interface WorkerScope {
  onmessage: ((e: MessageEvent<LodJob>) => void) | null;
  postMessage(message: LodReply, transfer: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;
scope.onmessage = (e) => {
  const { ticket, input } = e.data;
  const build = lodOfMesh(input);
  scope.postMessage({ ticket, build }, [build.reps.buffer, build.index.buffer, build.clusterOf.buffer, build.repFace.buffer]);
};
