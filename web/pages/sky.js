// The sky box's faces on the page, as the window's `Sky`: L and the checkbox switch between the
// sea's (the scene's own layers, in `dir`) and the labelled ones (data/sky/).

// All six faces are decoded first, and written over the layers they fill before the next fresh
// frame (`apply`), after the frame in progress: no sample of one sky mixes with the other's. A
// later ask wins over one still decoding.
export class Sky {
  constructor(tracer, sky, dir) {
    Object.assign(this, { tracer, sky, dir });
    this.asked = 0;
    this.pending = null;
  }

  // Decodes the faces of `which` ('labelled' or 'sea'); false where a later ask came meanwhile.
  async load(which) {
    const asked = ++this.asked;
    const files = which === 'labelled' ? this.sky.labelled : this.sky.sea.map((f) => `${this.dir}/${f}`);
    const faces = await Promise.all(files.map((file) => this.tracer.decodeLayer(file)));
    if (asked !== this.asked) return false;
    this.pending = { which, faces };
    return true;
  }

  // Writes the faces loaded last over their layers: which sky they are, or null for none.
  apply() {
    if (!this.pending) return null;
    const { which, faces } = this.pending;
    this.sky.layers.forEach((z, i) => this.tracer.writeLayer(z, faces[i]));
    this.pending = null;
    return which;
  }
}
