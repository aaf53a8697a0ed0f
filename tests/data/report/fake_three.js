// A stand-in for three.module.min.js in the report tests (the real one comes from npm).
export const REVISION = "fake-three-for-tests";
