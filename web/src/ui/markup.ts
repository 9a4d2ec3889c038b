// Markup as data: a tree that becomes DOM in the browser (toDom) or HTML text at build time
// (toHtml), so a screen written once can be both built by the app and written into index.html.

export interface Markup {
  tag: string;
  attrs: Readonly<Record<string, string | true>>;
  children: readonly (Markup | string)[];
}

type Attrs = Record<string, string | boolean | null | undefined>;

/** An element; attributes that are false, null or undefined are left out. */
export function m(tag: string, attrs: Attrs = {}, ...children: (Markup | string)[]): Markup {
  const kept: Record<string, string | true> = {};
  for (const [k, v] of Object.entries(attrs)) if (v !== false && v !== null && v !== undefined) kept[k] = v;
  return { tag, attrs: kept, children };
}

export function toDom(node: Markup): HTMLElement {
  const el = document.createElement(node.tag);
  for (const [k, v] of Object.entries(node.attrs)) el.setAttribute(k, v === true ? '' : v);
  for (const c of node.children) el.append(typeof c === 'string' ? document.createTextNode(c) : toDom(c));
  return el;
}

const escapes: Record<string, string> = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' };
const escape = (s: string) => s.replace(/[&<>"]/g, (c) => escapes[c]!);

export function toHtml(node: Markup): string {
  const attrs = Object.entries(node.attrs)
    .map(([k, v]) => (v === true ? ` ${k}` : ` ${k}="${escape(v)}"`))
    .join('');
  const inner = node.children.map((c) => (typeof c === 'string' ? escape(c) : toHtml(c))).join('');
  return `<${node.tag}${attrs}>${inner}</${node.tag}>`;
}
