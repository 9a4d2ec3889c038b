// Types of scripts/start_screen_html.mjs for the vite config.
import type { Plugin } from 'vite';

export function startScreenHtml(): Plugin;
