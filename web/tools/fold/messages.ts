// What the Fold tool tells the user.

export const foldMessages = {
  noCrease: 'Draw a fold line first',
  onAxis: 'Press a little further from the fold line',
  nothingToCollapse: 'Nothing to collapse here: precrease the lines first (Valley crease, Mountain crease)',
  stopped: 'The flap meets the paper in its way: it stops there',
} as const;
