# CLI end-to-end tests (label cli). Each test is a script in this folder.
