import { defineConfig } from "vite";

// `npm run build -- --outDir DIR` (CMake passes ${CMAKE_BINARY_DIR}/web).
// `npm run dev` proxies the API to a running `femesh serve` on FEMESH_URL.
export default defineConfig({
  base: "./",
  build: { outDir: "dist", emptyOutDir: true, chunkSizeWarningLimit: 1000, sourcemap: false },
  server: { proxy: { "/api": process.env.FEMESH_URL ?? "http://127.0.0.1:8080" } },
});
