#!/usr/bin/env node
// Runs the editor's end-to-end tests: each against its own `femesh serve` on
// the built-in sample in a fresh temporary folder and a fresh Chromium profile.
//   node web/e2e/run.mjs --femesh build/femesh --web build/web --artifacts build/web-artifacts [TEST...]
// Exit status 0 when every selected test passed. Screenshots go to --artifacts.
import { parseArgs } from "node:util";
import { resolve } from "node:path";
import { launchBrowser, openEditor, startServer, screenshot } from "./lib.mjs";
import { tests as base } from "./tests.mjs";
import { tests as rulesQualityKeys } from "../../tests/web/editor_rules_quality_keys.mjs";
import { tests as modelTabs } from "../../tests/web/editor_model_tabs.mjs";
import { tests as modelItems } from "../../tests/web/editor_model_items.mjs";
import { tests as ruleForms } from "../../tests/web/editor_rule_forms.mjs";

const tests = { ...base, ...rulesQualityKeys, ...modelTabs, ...modelItems, ...ruleForms };

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: { femesh: { type: "string", default: "/work/bin/femesh" }, web: { type: "string" }, artifacts: { type: "string", default: "web-artifacts" }, list: { type: "boolean" } },
});
if (values.list) { console.log(Object.keys(tests).join("\n")); process.exit(0); }
if (!values.web) { console.error("run.mjs: --web DIR (the built page) is required"); process.exit(2); }
const names = positionals.length ? positionals : Object.keys(tests);
for (const n of names) if (!tests[n]) { console.error(`run.mjs: no test ${n}; tests: ${Object.keys(tests).join(", ")}`); process.exit(2); }
const artifacts = resolve(values.artifacts);

let failed = 0;
for (const name of names) {
  const t0 = Date.now();
  // The server (femesh demo, then serve) and Chromium start side by side.
  const [server, browser] = await Promise.all([startServer(resolve(values.femesh), resolve(values.web)), launchBrowser()]);
  let page = null;
  try {
    const ed = await openEditor(browser.context, server.url);
    page = ed.page;
    await tests[name]({ page, api: server.api, artifacts, server });
    // 404: endpoints an older server lacks (the page degrades); 400: refusals a test provokes;
    // 409: values asked for a mesh already replaced (revision=, the page skips them).
    const bad = ed.errors.filter((e) => !/status of (404|400|409)/.test(e));
    if (bad.length) throw new Error(`page errors: ${bad.join("; ")}`);
    console.log(`PASS ${name} (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
  } catch (e) {
    failed++;
    console.log(`FAIL ${name}: ${e.message}`);
    if (!(e.name === "TestFailure")) console.log(e.stack);
    if (page) await screenshot(page, artifacts, `${name}_failed`).catch(() => {});
  } finally {
    await browser.close();
    await server.stop();
  }
}
process.exit(failed ? 1 : 0);
