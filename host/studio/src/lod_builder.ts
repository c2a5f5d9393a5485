// The page's side of the level-of-detail worker (lod_worker.ts): at most one build in flight and
// the newest request waiting, since a run can change its connectivity faster than a build takes
// and only the latest one is worth drawing. The worker is started at the first request (a small
// mesh never needs it); should it fail, builds go on synchronously on the main thread.

import { lodOfMesh, type LodInput, type LodOfMesh } from "./lod";
import type { LodJob, LodReply } from "./lod_worker";

/** What the builder needs of a Worker (a test passes its own). */
export interface LodWorkerLike {
  onmessage: ((e: { data: LodReply }) => void) | null;
  onerror: ((e: { message?: string }) => void) | null;
  postMessage(job: LodJob, transfer: Transferable[]): void;
  terminate(): void;
}

/** The worker bundle beside this one, with the session's token (every asset request needs it). */
export function startLodWorker(): LodWorkerLike {
  const url = new URL(`lod_worker.js${new URL(import.meta.url).search}`, import.meta.url);
  return new Worker(url, { type: "module", name: "level of detail" }) as unknown as LodWorkerLike;
}

interface Request<Context> {
  ticket: number;
  input: LodInput;
  context: Context;
}

/** Builds levels of detail; each request carries a context of the caller's, given back with its build. */
export class LodBuilder<Context> {
  private worker: LodWorkerLike | null = null;
  private workerFailed = false;
  private inFlight: Request<Context> | null = null;
  private waiting: Request<Context> | null = null;
  private nextTicket = 1;

  constructor(private readonly onBuilt: (build: LodOfMesh, context: Context) => void, private readonly makeWorker: () => LodWorkerLike = startLodWorker) {}

  /**
   * Asks for a level of detail of these arrays; they are only read, and copied when the build
   * starts, so they must not change meanwhile (stored frames' arrays never do). A request still
   * waiting is dropped for this one: it never gets a build.
   */
  request(input: LodInput, context: Context): void {
    this.waiting = { ticket: this.nextTicket++, input, context };
    this.startNext();
  }

  /** A build in flight or waiting. */
  get busy(): boolean {
    return this.inFlight !== null || this.waiting !== null;
  }

  private startNext(): void {
    if (this.inFlight || !this.waiting) return;
    const request = this.waiting;
    this.waiting = null;
    this.inFlight = request;
    const worker = this.workerOrNull();
    if (!worker) {
      // still asynchronous, as with the worker, so the caller sees one behaviour
      setTimeout(() => this.finish(request.ticket, lodOfMesh(request.input)), 0);
      return;
    }
    const { input } = request;
    const copy: LodInput = {
      vertexCount: input.vertexCount, targetClusters: input.targetClusters,
      positions: input.positions.slice(0, 3 * input.vertexCount), faceOffsets: input.faceOffsets.slice(), corners: input.corners.slice(),
    };
    worker.postMessage({ ticket: request.ticket, input: copy }, [copy.positions.buffer, copy.faceOffsets.buffer, copy.corners.buffer]);
  }

  private finish(ticket: number, build: LodOfMesh): void {
    const request = this.inFlight;
    if (request?.ticket !== ticket) return; // a reply of a worker given up on
    this.inFlight = null;
    this.startNext(); // the worker goes on with the waiting request while this one is installed
    this.onBuilt(build, request.context);
  }

  private workerOrNull(): LodWorkerLike | null {
    if (this.worker || this.workerFailed) return this.worker;
    try {
      const worker = this.makeWorker();
      worker.onmessage = (e) => this.finish(e.data.ticket, e.data.build);
      worker.onerror = (e) => this.giveUpWorker(e.message ?? "an error");
      this.worker = worker;
    } catch (e) {
      this.giveUpWorker(String(e));
    }
    return this.worker;
  }

  /** The worker could not start or failed: this build and the next ones on the main thread. */
  private giveUpWorker(why: string): void {
    console.error(`studio: the level-of-detail worker failed (${why}); building on the main thread instead`);
    this.workerFailed = true;
    this.worker?.terminate();
    this.worker = null;
    const lost = this.inFlight;
    this.inFlight = null;
    if (lost && !this.waiting) this.waiting = lost;
    this.startNext();
  }
}
