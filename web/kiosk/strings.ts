// Every string the kiosk shows, in English and Japanese (the paper's system
// was shown in a gallery in Japan). A typed table: a string missing in one
// language is a type error, not a blank button.

export const languages = ['en', 'ja'] as const;
export type Language = (typeof languages)[number];

export interface KioskStrings {
  /** The attract loop's big line. */
  invitation: string;
  invitationDetail: string;
  /** The button that starts on the model shown, at the step shown. */
  foldAlong: (title: string) => string;
  /** "Step 3 of 9". */
  step: (n: number, total: number) => string;
  undo: string;
  restart: string;
  squash: string;
  /** The tool button names the tool it switches to. */
  toolCrease: string;
  toolFold: string;
  next: string;
  qr: string;
  /** The key that runs a command, on its button. */
  keyLabel: (key: string) => string;
  /** The tool in use, and what it does. */
  usingCrease: string;
  usingFold: string;
  stillFolding: string;
  returningIn: (seconds: number) => string;
  touchToContinue: string;
  takeItHome: string;
  scanHint: string;
  nothingToTakeHome: string;
  close: string;
  recovering: string;
}

export const kioskStrings: Record<Language, KioskStrings> = {
  en: {
    invitation: 'Touch to fold',
    invitationDetail: 'Fold a sheet of virtual paper: draw a crease, then turn a face over it.',
    foldAlong: (title) => `Fold along: ${title}`,
    step: (n, total) => `Step ${n} of ${total}`,
    undo: 'Undo',
    restart: 'Start over',
    squash: 'Squash',
    toolCrease: 'Crease',
    toolFold: 'Fold',
    next: 'Next model',
    qr: 'Take it home',
    keyLabel: (key) => `key ${key.toUpperCase()}`,
    usingCrease: 'Crease: drag a line across the paper',
    usingFold: 'Fold: drag a face over its crease',
    stillFolding: 'Still folding?',
    returningIn: (seconds) => `Back to the gallery in ${seconds} s`,
    touchToContinue: 'Touch the screen to go on folding.',
    takeItHome: 'Take your fold home',
    scanHint: 'Scan with your phone: the link replays your fold step by step.',
    nothingToTakeHome: 'Fold something first: the code holds the steps you made.',
    close: 'Close',
    recovering: 'One moment…',
  },
  ja: {
    invitation: 'タッチして折ってみよう',
    invitationDetail: '画面の中の紙を折ります。折り線を引いて、面をめくってください。',
    foldAlong: (title) => `いっしょに折る：${title}`,
    step: (n, total) => `${total} 手順中 ${n}`,
    undo: '元に戻す',
    restart: 'はじめから',
    squash: 'つぶす',
    toolCrease: '折り線',
    toolFold: '折る',
    next: '次の作品',
    qr: '持ち帰る',
    keyLabel: (key) => `${key.toUpperCase()} キー`,
    usingCrease: '折り線：紙の上をなぞって線を引きます',
    usingFold: '折る：面をドラッグして折り線でめくります',
    stillFolding: 'まだ折っていますか？',
    returningIn: (seconds) => `あと ${seconds} 秒でギャラリーに戻ります`,
    touchToContinue: '画面にタッチすると続けられます。',
    takeItHome: '作品を持ち帰る',
    scanHint: 'スマートフォンで読み取ると、折った手順が再生されます。',
    nothingToTakeHome: 'まず何か折ってください。コードには折った手順が入ります。',
    close: '閉じる',
    recovering: '少々お待ちください…',
  },
};

/**
 * The gallery's titles and captions in Japanese, keyed by the English text of
 * public/gallery/*.json. A caption with no entry is shown as it is.
 */
const galleryJapanese: Record<string, string> = {
  'Paper airplane': '紙飛行機',
  'Drinking cup': 'コップ',
  'Draw the centre line': '中心線を引く',
  'Draw a line from the top middle to the middle of the left edge': '上の辺の中央から左の辺の中央へ線を引く',
  'Valley-fold the top left corner to the centre line': '左上の角を中心線へ谷折りする',
  'Draw a line from the top middle to the middle of the right edge': '上の辺の中央から右の辺の中央へ線を引く',
  'Valley-fold the top right corner to the centre line': '右上の角を中心線へ谷折りする',
  'Draw a line from the nose halving the angle at the left': '先端から左の角を二等分する線を引く',
  'Valley-fold the left edge to the centre line': '左の辺を中心線へ谷折りする',
  'Draw a line from the nose halving the angle at the right': '先端から右の角を二等分する線を引く',
  'Valley-fold the right edge to the centre line': '右の辺を中心線へ谷折りする',
  'Mountain-fold in half along the centre line, the left half behind': '中心線で半分に山折りし、左半分を後ろへ',
  'Draw the wing line, from the nose to the middle of the bottom edge': '先端から下の辺の中央へ翼の線を引く',
  'Valley-fold the near wing up to stand square': '手前の翼を谷折りで直角に起こす',
  'Mountain-fold the far wing down behind to stand square: the dart': '奥の翼を山折りで後ろへ直角に下ろす：紙飛行機のできあがり',
  'Draw the diagonal': '対角線を引く',
  'Valley-fold the top left half over onto the other: a triangle': '左上の半分をもう半分へ谷折りして三角にする',
  'Draw a line across the top corner': '上の角に線を引く',
  'Valley-fold the top corner down to the bottom edge': '上の角を下の辺まで谷折りする',
  "Draw a line across the left corner, from the first corner's tip": '最初の角の先から左の角に線を引く',
  'Valley-fold the left corner across to the right edge': '左の角を右の辺まで谷折りする',
  "Draw a line between the two corners' tips": '二つの角の先を結ぶ線を引く',
  'Valley-fold the front flap of the right angle over the corners': '直角の手前の一枚を角の上へ谷折りする',
  'Mountain-fold the back flap behind: the cup': '奥の一枚を後ろへ山折りする：コップのできあがり',
  'Waterbomb base': '風船の基本形',
  'Crane (折鶴)': '折鶴',
  'Mountain-crease the diagonal (fold it behind and unfold)': '対角線に山折りの折り筋をつける（後ろへ折って戻す）',
  'Mountain-crease the other diagonal': 'もう一方の対角線に山折りの折り筋をつける',
  'Valley-crease the horizontal midline (fold it towards you and unfold)': '横の中心線に谷折りの折り筋をつける（手前へ折って戻す）',
  'Collapse: take the middle of the top edge down to the bottom edge; the sides fold in and the top half goes behind': 'たたむ：上の辺の中央を下の辺まで下ろす。両側が折り込まれ、上半分が後ろへ',
  'Valley-crease the diagonal (fold it towards you and unfold)': '対角線に谷折りの折り筋をつける（手前へ折って戻す）',
  'Valley-crease the other diagonal': 'もう一方の対角線に谷折りの折り筋をつける',
  'Mountain-crease the vertical centre line (fold it behind and unfold)': '縦の中心線に山折りの折り筋をつける（後ろへ折って戻す）',
  'Mountain-crease the horizontal centre line': '横の中心線に山折りの折り筋をつける',
  'Collapse into the square base: one corner taken down onto the opposite one, the sides folding in': '正方基本形にたたむ：角を向かいの角へ下ろし、両側を折り込む',
  "The petal fold's lines: the lower edges to the centre line, the top triangle down (creased through every layer)": '花弁折りの折り筋：下の辺を中心線に合わせ、上の三角を下へ（すべての層に折り筋をつける）',
  'Petal-fold the front: its bottom corner lifted up, the sides folding in': '手前を花弁折り：下の角を持ち上げ、両側を折り込む',
  'Turn over': '裏返す',
  'Petal-fold the back the same way: the bird base': '後ろも同じように花弁折り：鶴の基本形',
  'Draw the line narrowing one leg: from the bottom point, halving the angle': '脚を細くする線を引く：下の角から角度を二等分',
  "Draw the other leg's line": 'もう一方の脚の線を引く',
  'Narrow the leg: its lower edge to the centre line': '脚を細く：下の辺を中心線に合わせて折る',
  'Narrow the other leg': 'もう一方の脚を細く折る',
  'Narrow the legs behind the same way': '後ろの脚も同じように細く折る',
  'And the other': 'もう一方も',
  "Draw the tail's line across one leg": '片方の脚に尾の線を引く',
  'Inside-reverse-fold the tail up': '尾を中割り折りで上げる',
  "Draw the neck's line across the other leg": 'もう一方の脚に首の線を引く',
  'Inside-reverse-fold the neck up': '首を中割り折りで上げる',
  "Draw the head's line across the neck's tip": '首の先に頭の線を引く',
  'Inside-reverse-fold the head down': '頭を中割り折りで下げる',
  "Draw the wings' line across the body": '胴に翼の線を引く',
  'Fold the front wing down and open it square to the body': '手前の翼を下へ折り、胴と直角に広げる',
  'Open the back wing the same way: the crane': '奥の翼も同じように広げる：鶴のできあがり',
};

/** A gallery title or caption in the kiosk's language. */
export function galleryText(text: string, language: Language): string {
  return language === 'ja' ? (galleryJapanese[text] ?? text) : text;
}

/** `?lang=` when given, else the first of the browser's languages the kiosk has, else English. */
export function chooseLanguage(requested: Language | null, browserLanguages: readonly string[]): Language {
  if (requested) return requested;
  for (const tag of browserLanguages) {
    const primary = tag.toLowerCase().split('-')[0];
    if (primary === 'ja' || primary === 'en') return primary;
  }
  return 'en';
}
