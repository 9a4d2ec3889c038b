// The consumption marker (an amber chevron, docs/game.md) goes over the paramecium the player has
// swallowed: the renderer finds it by the soft body's `owner` field (docs/state-buffer.md), and
// shows none before or once it is eaten. Amber pixels are counted in the page (no image library
// in Node).
import { expect, test, type Page } from '@playwright/test';
import { holdKey, openAt, pastTarget, steer, until } from './game_helpers';

test.use({ viewport: { width: 640, height: 400 } });

/** Pixels of the picture that are clearly amber (the chevron; the bright-field picture has no
 * saturated orange), between the HUD at the top (the score is amber too) and the tip line. */
async function amberPixels(page: Page, png: Buffer): Promise<number> {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d')!;
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = c.width * 4 * 90; i < c.width * 4 * (c.height - 70); i += 4)
      if (d[i]! > 190 && d[i]! - d[i + 2]! > 110 && d[i + 1]! > 90 && d[i]! - d[i + 1]! > 30) n++;
    return n;
  }, png.toString('base64'));
}

test('the consumption marker goes over the paramecium the player swallowed, found by its owner field', async ({ page }, testInfo) => {
  const picture = (name: string) => page.locator('#view canvas').screenshot({ path: testInfo.outputPath(name) });
  const s0 = await openAt(page, '/?mode=game&scene=test-swallow&timeLimit=300');
  expect(s0.hints).toBe(true);
  expect(await amberPixels(page, await picture('before.png')), 'no marker before anything is inside').toBeLessThan(5);
  const inside = await steer(
    page,
    (s) => (s.nearestRigidCell ? pastTarget(s, s.nearestRigidCell.x, s.nearestRigidCell.y, 3) : s.player),
    (s) => s.absorbed.rigidCells >= 1,
    90_000,
    'swallowing the paramecium',
  );
  expect(inside.absorbed.rigidCells).toBe(1);
  await page.waitForTimeout(400);
  expect(await amberPixels(page, await picture('marker.png')), 'the amber chevron over the swallowed cell').toBeGreaterThan(30);
  // Eaten: the marker goes; the grown cytoplasm (generation 1) is drawn in its own tint (grown.png).
  const eaten = await holdKey(page, 'q', (s) => s.consumed.rigidCells >= 1, 60_000, 'consuming the paramecium');
  await until(page, (s, a) => s.player!.area > a + 5, inside.player!.area, 20_000, 'growth');
  expect(eaten.absorbed.rigidCells).toBe(0);
  expect(await amberPixels(page, await picture('grown.png')), 'no marker once eaten').toBeLessThan(5);
});
