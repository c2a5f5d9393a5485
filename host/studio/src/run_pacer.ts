// What the page shows about a run in progress (the boxes' times and run counts, the toolbar, the
// log's frame lines) changes every frame. Redrawn at every frame, the page's own repaint costs
// a software renderer more than the 3D view does (headless Chromium, SwiftShader), so while a run
// goes on these are refreshed at most a few times a second; when it stops, at once.

export const RUN_REFRESH_MS = 250;

export class RunPacer {
  private timer: number | null = null;
  private last = -Infinity;

  constructor(private readonly refresh: () => void, private readonly intervalMs = RUN_REFRESH_MS) {}

  /** Asks for a refresh: now when `now` (the run stopped), else within the interval. */
  request(now: boolean): void {
    if (now) {
      this.cancel();
      this.run();
      return;
    }
    if (this.timer !== null) return;
    const wait = Math.max(0, this.last + this.intervalMs - performance.now());
    this.timer = window.setTimeout(() => {
      this.timer = null;
      this.run();
    }, wait);
  }

  private run(): void {
    this.last = performance.now();
    this.refresh();
  }

  private cancel(): void {
    if (this.timer !== null) window.clearTimeout(this.timer);
    this.timer = null;
  }
}
