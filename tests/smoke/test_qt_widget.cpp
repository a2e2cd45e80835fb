// Qt Widgets work headless: an ImageView grabbed offscreen shows the image it was given, scaled and centred.
#include "infosearch/widgets/image_view.h"

#include <QtTest>

using infosearch::widgets::ImageView;

class TestQtWidget : public QObject {
  Q_OBJECT
private slots:
  void grabShowsImageCentredWithBackgroundAround() {
    QImage image(100, 50, QImage::Format_RGB32);
    image.fill(QColor(255, 0, 0));
    for (int y = 0; y < 50; ++y) {
      for (int x = 50; x < 100; ++x) image.setPixelColor(x, y, QColor(0, 0, 255));  // right half blue
    }
    ImageView view;
    view.resize(200, 200);
    view.setImage(image);
    const QImage shot = view.grab().toImage();
    QCOMPARE(shot.size(), QSize(200, 200));
    // Scaled ×2 to 200×100, centred vertically: rows 50..149 hold the image.
    QCOMPARE(view.imageRect(), QRect(0, 50, 200, 100));
    QCOMPARE(shot.pixelColor(40, 100), QColor(255, 0, 0));
    QCOMPARE(shot.pixelColor(160, 100), QColor(0, 0, 255));
    const QColor background = shot.pixelColor(100, 10);
    QVERIFY(background != QColor(255, 0, 0) && background != QColor(0, 0, 255));
    QCOMPARE(shot.pixelColor(100, 190), background);
  }
};

QTEST_MAIN(TestQtWidget)
#include "test_qt_widget.moc"
