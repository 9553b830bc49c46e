// Validate a glTF file (.glb or .gltf) with the Khronos glTF validator (npm
// gltf-validator, pinned in package.json): prints the report's counts and first
// messages as one JSON line; exit 1 when the file cannot be read.
const fs = require("fs");
const path = require("path");
const validator = require("gltf-validator");

const file = process.argv[2];
const data = new Uint8Array(fs.readFileSync(file));
validator
  .validateBytes(data, {
    uri: path.basename(file),
    externalResourceFunction: () => Promise.reject(new Error("no external resources")),
  })
  .then((report) => {
    const { numErrors, numWarnings, messages } = report.issues;
    console.log(JSON.stringify({ numErrors, numWarnings, messages: messages.slice(0, 10) }));
  })
  .catch((error) => {
    console.error(String(error));
    process.exit(1);
  });
