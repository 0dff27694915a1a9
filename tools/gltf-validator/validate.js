// node validate.js FILE.glb|FILE.gltf: runs the Khronos glTF-Validator on one
// self-contained file (tests/export) and prints its issue counts and every
// error and warning, one line each. Exit status 0 only with no errors.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate.js FILE.glb|FILE.gltf');
  process.exit(2);
}
validator
  .validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 100,
    // The exports are self-contained: an external reference is a fault.
    externalResourceFunction: (uri) => Promise.reject(new Error('external resource ' + uri)),
  })
  .then((report) => {
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ` +
                `${i.numHints} hints (glTF-Validator ${report.validatorVersion})`);
    for (const m of i.messages)
      if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
    process.exit(i.numErrors === 0 ? 0 : 1);
  })
  .catch((error) => {
    console.error(`${file}: validator failed: ${error}`);
    process.exit(1);
  });
