"""Small reusable widgets: fields, playback bar, flow layout, plot export."""
