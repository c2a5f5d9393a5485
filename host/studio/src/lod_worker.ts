// The 3D view's level-of-detail builds, off the page's main thread: building one for a million
// vertices takes hundreds of milliseconds, during which the page could neither take frames off
// the socket nor draw. Bundled on its own (build.mjs) as assets/lod_worker.js; lod_builder.ts
// is the page's side and says what the jobs are. The level of detail last made is kept here, so
// that a tear's few moved corners patch it instead of building it anew.

import { lodArrays, LodJobRunner, type LodJob, type LodReply } from "./lod_builder";

/** The part of a dedicated worker's global scope used here (the DOM library has no worker types). */
interface WorkerScope {
  onmessage: ((e: MessageEvent<LodJob>) => void) | null;
  postMessage(message: LodReply, transfer: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;
const runner = new LodJobRunner();
scope.onmessage = (e) => {
  const reply = runner.run(e.data);
  scope.postMessage(reply, reply.lod ? lodArrays(reply.lod).map((a) => a.buffer) : []);
};
