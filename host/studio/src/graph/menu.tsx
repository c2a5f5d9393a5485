// The context menu of a box: rename, delete, copy, move (earlier, later, to another line),
// breakpoint and bypass.
import { memo } from "react";

export interface MenuItem {
  label: string;
  testid?: string;
  disabled?: boolean;
  run?: () => void;
  children?: MenuItem[];
}

export const Menu = memo(function Menu({ x, y, items, onClose }: { x: number; y: number; items: MenuItem[]; onClose: () => void }) {
  return (
    <div className="mm-menu-backdrop" onMouseDown={onClose} onContextMenu={(e) => (e.preventDefault(), onClose())}>
      <div className="mm-menu" style={{ left: x, top: y }} onMouseDown={(e) => e.stopPropagation()} data-testid="graph-menu">
        {items.map((it) => (
          <MenuEntry key={it.label} item={it} onClose={onClose} />
        ))}
      </div>
    </div>
  );
});

function MenuEntry({ item, onClose }: { item: MenuItem; onClose: () => void }) {
  if (item.children)
    return (
      <div className="mm-menu-item mm-menu-sub">
        {item.label} ▸
        <div className="mm-menu mm-submenu">
          {item.children.map((c) => (
            <MenuEntry key={c.label} item={c} onClose={onClose} />
          ))}
        </div>
      </div>
    );
  return (
    <div
      className={"mm-menu-item" + (item.disabled ? " mm-disabled" : "")}
      data-testid={item.testid}
      onClick={() => {
        if (item.disabled) return;
        item.run?.();
        onClose();
      }}
    >
      {item.label}
    </div>
  );
}
