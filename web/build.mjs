// Bundle the viewer (three.js from npm + web/src) into prtar's package data, where
// `prtar export` copies it from: src/prtar/web/static/{prtar-viewer.js,index.html}.
import { build } from "esbuild";
import { copyFileSync, mkdirSync } from "node:fs";

// node build.mjs [OUT_DIR]: another folder (the bundle freshness test) instead of the package's
const out = process.argv[2] ? `${process.argv[2].replace(/\/$/, "")}/`
  : new URL("../src/prtar/web/static/", import.meta.url).pathname;
mkdirSync(out, { recursive: true });
await build({
  entryPoints: [new URL("src/main.js", import.meta.url).pathname],
  bundle: true,
  format: "esm",
  minify: true,
  target: "es2020",
  legalComments: "eof",
  outfile: `${out}prtar-viewer.js`,
  logLevel: "warning",
});
for (const page of ["index.html", "embed.html"]) {
  copyFileSync(new URL(`src/${page}`, import.meta.url).pathname, `${out}${page}`);
}
