// The process-line graph pane (docs/design/0016-studio.md, graph_api.ts): mounts React Flow
// into the shell's container and shows the model and the run it is given.
import { createRoot } from "react-dom/client";
import { ReactFlowProvider } from "@xyflow/react";
import "@xyflow/react/dist/style.css";
import "./styles.css";
import type { CreateGraphPane } from "../graph_api";
import { PaneStore } from "./store";
import { GraphView } from "./GraphView";

export const createGraphPane: CreateGraphPane = (container, specs, host) => {
  const store = new PaneStore();
  const root = createRoot(container);
  const render = (list: typeof specs) =>
    root.render(
      <ReactFlowProvider>
        <GraphView store={store} specs={list} host={host} />
      </ReactFlowProvider>,
    );
  render(specs);
  return {
    setSpecs(list) {
      render(list);
    },
    setModel(doc, structure) {
      store.update({ doc, structure });
    },
    setRun(run) {
      store.update({ run });
    },
    reveal(instance) {
      store.reveal(instance);
    },
    destroy() {
      root.unmount();
    },
  };
};
