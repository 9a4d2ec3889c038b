// The UI's styles, adopted once per document as a constructed stylesheet by the embeds (mount.ts):
// no <style> or <link> for a host page to add, and nothing a strict Content-Security-Policy
// (style-src 'self') blocks. The standalone page links the same file instead (main.ts).
import css from './ui.css?inline';

let adopted: CSSStyleSheet | null = null;

export function adoptStyles(doc: Document = document): void {
  if (adopted && doc.adoptedStyleSheets.includes(adopted)) return;
  adopted ??= new CSSStyleSheet();
  adopted.replaceSync(css);
  doc.adoptedStyleSheets = [...doc.adoptedStyleSheets, adopted];
}
