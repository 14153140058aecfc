# GitHub Classroom's autograding for the phong-lab exercises: copy this file to the assignment's
# template repository as .github/workflows/classroom.yml. Each push checks the student's
# exercises/ folder with `phong-lab check`; an exercise that fails fails its test (and the run),
# and Classroom records the points. Set PHONG_LAB_GIT (and PHONG_LAB_REF) to where your course
# keeps phong-lab's source; the built binary is cached, so only the first run builds it.
name: Autograding
on: [push, workflow_dispatch]
permissions:
  checks: write
  actions: read
  contents: read
env:
  PHONG_LAB_GIT: https://github.com/YOUR-COURSE/phong-lab
  PHONG_LAB_REF: main
jobs:
  grade:
    runs-on: ubuntu-24.04
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4
      # lavapipe, Mesa's Vulkan on the CPU: a runner has no GPU.
      - run: sudo apt-get update && sudo apt-get install -y mesa-vulkan-drivers libvulkan1 libudev-dev libasound2-dev
      - uses: actions/cache@v4
        with:
          path: ~/.cargo/bin/phong-lab
          key: phong-lab-${{ env.PHONG_LAB_REF }}
      - run: command -v phong-lab || cargo install --locked --git "$PHONG_LAB_GIT" --branch "$PHONG_LAB_REF" phong-lab
      - run: phong-lab exercise list
      - id: ambient
        uses: classroom-resources/autograding-command-grader@v1
        with: { test-name: "1. ambient", command: "phong-lab check exercises/01-ambient.wgsl", timeout: 10, max-score: 10 }
      - id: diffuse
        uses: classroom-resources/autograding-command-grader@v1
        with: { test-name: "2. diffuse", command: "phong-lab check exercises/02-diffuse.wgsl", timeout: 10, max-score: 10 }
      - id: specular
        uses: classroom-resources/autograding-command-grader@v1
        with: { test-name: "3. specular", command: "phong-lab check exercises/03-specular.wgsl", timeout: 10, max-score: 15 }
      - id: distance
        uses: classroom-resources/autograding-command-grader@v1
        with: { test-name: "4. distance", command: "phong-lab check exercises/04-distance.wgsl", timeout: 10, max-score: 20 }
      - id: gouraud
        uses: classroom-resources/autograding-command-grader@v1
        with: { test-name: "5. gouraud", command: "phong-lab check exercises/05-gouraud.wgsl", timeout: 10, max-score: 15 }
      - id: texture
        uses: classroom-resources/autograding-command-grader@v1
        with: { test-name: "6. texture", command: "phong-lab check exercises/06-texture.wgsl", timeout: 10, max-score: 15 }
      - id: spot
        uses: classroom-resources/autograding-command-grader@v1
        with: { test-name: "7. spot", command: "phong-lab check exercises/07-spot.wgsl", timeout: 10, max-score: 15 }
      - uses: classroom-resources/autograding-grading-reporter@v1
        if: always()
        env:
          AMBIENT_RESULTS: "${{ steps.ambient.outputs.result }}"
          DIFFUSE_RESULTS: "${{ steps.diffuse.outputs.result }}"
          SPECULAR_RESULTS: "${{ steps.specular.outputs.result }}"
          DISTANCE_RESULTS: "${{ steps.distance.outputs.result }}"
          GOURAUD_RESULTS: "${{ steps.gouraud.outputs.result }}"
          TEXTURE_RESULTS: "${{ steps.texture.outputs.result }}"
          SPOT_RESULTS: "${{ steps.spot.outputs.result }}"
        with:
          runners: ambient,diffuse,specular,distance,gouraud,texture,spot
      # The run fails while any exercise fails (or is missing), with each file's diagnosis.
      - run: phong-lab check exercises/
