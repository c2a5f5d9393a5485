// The page's side of the level-of-detail worker (lod_worker.ts), and the jobs both sides speak:
// at most one job in flight and the newest request waiting, since a run can change its
// connectivity faster than a build takes and only the latest one is worth drawing. A request
// whose faces are those of the previous one (a tear moves corners, nothing else) is sent as the
// corners that changed, a few kilobytes, and patches the worker's level of detail; any other as
// copies of the whole mesh, transferred. The worker is started at the first request (a small
// mesh never needs it); should it fail, jobs go on synchronously on the main thread.

import { cornerChanges, sameFaceOffsets } from "./geometry_frame";
import { IncrementalLod, type LodInput, type LodOfMesh } from "./lod";

export type LodJob =
  | { ticket: number; kind: "build"; input: LodInput }
  /** corners set to vertices (pairs corner, vertex) in the mesh of the job before */
  | { ticket: number; kind: "patch"; pairs: Uint32Array; vertexCount: number };

export interface LodReply {
  ticket: number;
  /** null: the kept level of detail could not follow the patch; the request is to be built anew */
  lod: LodOfMesh | null;
}

/** A patch of more corners than this share of them is sent as a build (as the server does, a sixteenth). */
const MOST_PATCHED_SHARE = 1 / 16;

/** Runs the jobs in order, keeping the last level of detail for the next patch. */
export class LodJobRunner {
  private kept: IncrementalLod | null = null;

  run(job: LodJob): LodReply {
    if (job.kind === "build") {
      const { kept, lod } = IncrementalLod.build(job.input);
      this.kept = kept;
      return { ticket: job.ticket, lod };
    }
    const lod = this.kept?.patch(job.pairs, job.vertexCount) ?? null;
    if (!lod) this.kept = null;
    return { ticket: job.ticket, lod };
  }
}

/** A reply's arrays, to transfer (each is the reply's own). */
export function lodArrays(lod: LodOfMesh): Uint32Array[] {
  return [lod.reps, lod.index, lod.clusterOf, lod.repFace];
}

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

/** Builds levels of detail; each request carries a context of the caller's, given back with its level of detail. */
export class LodBuilder<Context> {
  private worker: LodWorkerLike | null = null;
  private workerFailed = false;
  /** runs the jobs when there is no worker */
  private readonly mainThreadRunner = new LodJobRunner();
  /** the mesh of the last job sent: the one the runner keeps a level of detail of */
  private runnerHas: LodInput | null = null;
  private inFlight: Request<Context> | null = null;
  private waiting: Request<Context> | null = null;
  private nextTicket = 1;

  constructor(private readonly onBuilt: (lod: LodOfMesh, context: Context) => void, private readonly makeWorker: () => LodWorkerLike = startLodWorker) {}

  /**
   * Asks for a level of detail of these arrays; they are only read (copied when a build starts),
   * so they must not change meanwhile (stored frames' arrays never do). A request still waiting
   * is dropped for this one: it never gets a level of detail.
   */
  request(input: LodInput, context: Context): void {
    this.waiting = { ticket: this.nextTicket++, input, context };
    this.startNext();
  }

  /** A job in flight or waiting. */
  get busy(): boolean {
    return this.inFlight !== null || this.waiting !== null;
  }

  private startNext(): void {
    if (this.inFlight || !this.waiting) return;
    const request = this.waiting;
    this.waiting = null;
    this.inFlight = request;
    const worker = this.workerOrNull();
    const job = this.jobFor(request);
    if (!worker) {
      // still asynchronous, as with the worker, so the caller sees one behaviour
      setTimeout(() => this.finish(this.mainThreadRunner.run(job)), 0);
      return;
    }
    worker.postMessage(job, job.kind === "patch" ? [job.pairs.buffer] : [job.input.positions.buffer, job.input.faceOffsets.buffer, job.input.corners.buffer]);
  }

  /** A patch when the runner has the same faces and no more vertices, else a build of copies the runner may keep. */
  private jobFor(request: Request<Context>): LodJob {
    const { input, ticket } = request;
    const has = this.runnerHas;
    this.runnerHas = input;
    const pairs = has && input.vertexCount >= has.vertexCount && sameFaceOffsets(has.faceOffsets, input.faceOffsets)
      ? cornerChanges(has.corners, input.corners, Math.floor(input.corners.length * MOST_PATCHED_SHARE)) : null;
    if (pairs) return { ticket, kind: "patch", pairs, vertexCount: input.vertexCount };
    const copy: LodInput = {
      vertexCount: input.vertexCount, targetClusters: input.targetClusters,
      positions: input.positions.slice(0, 3 * input.vertexCount), faceOffsets: input.faceOffsets.slice(), corners: input.corners.slice(),
    };
    return { ticket, kind: "build", input: copy };
  }

  private finish(reply: LodReply): void {
    const request = this.inFlight;
    if (request?.ticket !== reply.ticket) return; // a reply of a worker given up on
    this.inFlight = null;
    if (!reply.lod) {
      // the runner could not patch: build this request anew, unless a newer one waits
      this.runnerHas = null;
      this.waiting ??= request;
      this.startNext();
      return;
    }
    this.startNext(); // the worker goes on with the waiting request while this one is installed
    this.onBuilt(reply.lod, request.context);
  }

  private workerOrNull(): LodWorkerLike | null {
    if (this.worker || this.workerFailed) return this.worker;
    try {
      const worker = this.makeWorker();
      worker.onmessage = (e) => this.finish(e.data);
      worker.onerror = (e) => this.giveUpWorker(e.message ?? "an error");
      this.worker = worker;
    } catch (e) {
      this.giveUpWorker(String(e));
    }
    return this.worker;
  }

  /** The worker could not start or failed: this job and the next ones on the main thread. */
  private giveUpWorker(why: string): void {
    console.error(`studio: the level-of-detail worker failed (${why}); building on the main thread instead`);
    this.workerFailed = true;
    this.worker?.terminate();
    this.worker = null;
    this.runnerHas = null; // what the worker kept is gone
    const lost = this.inFlight;
    this.inFlight = null;
    if (lost && !this.waiting) this.waiting = lost;
    this.startNext();
  }
}
