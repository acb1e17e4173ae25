#!/usr/bin/env node
// Runs the Khronos glTF validator (npm gltf-validator) on one file and prints its JSON
// report; exits 0 when the report has no errors, 3 otherwise. Usage:
//   NODE_PATH=DIR/node_modules node validate_gltf.js FILE.glb
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const file = process.argv[2];
const bytes = new Uint8Array(fs.readFileSync(file));
validator.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 1000,
  externalResourceFunction: () => Promise.reject(new Error('assets are self-contained')),
}).then((report) => {
  process.stdout.write(JSON.stringify(report, null, 1) + '\n');
  process.exit(report.issues.numErrors === 0 ? 0 : 3);
}, (error) => {
  process.stderr.write(`validator failed: ${error}\n`);
  process.exit(2);
});
